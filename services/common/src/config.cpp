#include "tiki/common/config.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <variant>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace tiki {

struct Config::Entry {
  std::string key;
  std::string unit;
  std::string meaning;
  bool live = false;
  bool per_process = false;  // differs per process: the shipped file shows it as a comment
  std::string default_text;
  std::string origin = "default";
  std::variant<double*, int*, bool*, std::string*> target;  // the value: a Param's or a bound field
  std::shared_ptr<void> owned;  // the Param of add(); none for bind()
  std::vector<std::function<void()>> watchers;
};

namespace {

std::string fmt_double(double v) { return fmt::format("{}", v); }

// Parsers leave `out` untouched unless the whole text is a valid value.
bool parse_double(const std::string& t, double& out) {
  double v = 0;
  const char* e = t.data() + t.size();
  auto r = std::from_chars(t.data(), e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parse_int(const std::string& t, int& out) {
  int v = 0;
  const char* e = t.data() + t.size();
  auto r = std::from_chars(t.data(), e, v);
  if (r.ec != std::errc() || r.ptr != e) return false;
  out = v;
  return true;
}

bool parse_bool(const std::string& t, bool& out) {
  if (t == "true" || t == "1" || t == "yes" || t == "on") { out = true; return true; }
  if (t == "false" || t == "0" || t == "no" || t == "off") { out = false; return true; }
  return false;
}

std::string text_of(double v) { return fmt_double(v); }
std::string text_of(int v) { return std::to_string(v); }
std::string text_of(bool v) { return v ? "true" : "false"; }
std::string text_of(const std::string& v) { return v; }

}  // namespace

Config::Config(std::string name, std::string summary)
    : name_(std::move(name)), summary_(std::move(summary)) {}

Config::~Config() = default;

Config::Entry& Config::declare(const std::string& key, const std::string& unit,
                               const std::string& meaning, bool live) {
  if (find(key) != nullptr) throw std::logic_error("parameter declared twice: " + key);
  auto e = std::make_unique<Entry>();
  e->key = key;
  e->unit = unit;
  e->meaning = meaning;
  e->live = live;
  entries_.push_back(std::move(e));
  return *entries_.back();
}

template <class T>
Config::Param<T>& Config::add_param(const std::string& key, T def, const std::string& unit,
                                    const std::string& meaning, bool live) {
  auto p = std::make_unique<Param<T>>();
  p->value_ = std::move(def);
  bind(key, p->value_, unit, meaning, live);
  Param<T>& out = *p;
  find(key)->owned = std::shared_ptr<void>(std::move(p));
  return out;
}

Config::Param<double>& Config::add(const std::string& key, double def, const std::string& unit,
                                   const std::string& meaning, bool live) {
  return add_param(key, def, unit, meaning, live);
}
Config::Param<int>& Config::add(const std::string& key, int def, const std::string& unit,
                                const std::string& meaning, bool live) {
  return add_param(key, def, unit, meaning, live);
}
Config::Param<bool>& Config::add(const std::string& key, bool def, const std::string& unit,
                                 const std::string& meaning, bool live) {
  return add_param(key, def, unit, meaning, live);
}
Config::Param<std::string>& Config::add(const std::string& key, const std::string& def,
                                        const std::string& unit, const std::string& meaning,
                                        bool live) {
  return add_param(key, def, unit, meaning, live);
}

template <class T>
void Config::bind_value(const std::string& key, T& field, const std::string& unit,
                        const std::string& meaning, bool live) {
  Entry& e = declare(key, unit, meaning, live);
  e.target = &field;
  e.default_text = text_of(field);
}
void Config::bind(const std::string& key, double& field, const std::string& unit,
                  const std::string& meaning, bool live) {
  bind_value(key, field, unit, meaning, live);
}
void Config::bind(const std::string& key, int& field, const std::string& unit,
                  const std::string& meaning, bool live) {
  bind_value(key, field, unit, meaning, live);
}
void Config::bind(const std::string& key, bool& field, const std::string& unit,
                  const std::string& meaning, bool live) {
  bind_value(key, field, unit, meaning, live);
}
void Config::bind(const std::string& key, std::string& field, const std::string& unit,
                  const std::string& meaning, bool live) {
  bind_value(key, field, unit, meaning, live);
}

Config::Entry* Config::find(const std::string& key) {
  for (auto& e : entries_) {
    if (e->key == key) return e.get();
  }
  return nullptr;
}
const Config::Entry* Config::find(const std::string& key) const {
  for (const auto& e : entries_) {
    if (e->key == key) return e.get();
  }
  return nullptr;
}

bool Config::set(Entry& e, const std::string& text, const std::string& origin) {
  bool ok = std::visit(
      [&](auto* p) {
        using V = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<V, double>) return parse_double(text, *p);
        else if constexpr (std::is_same_v<V, int>) return parse_int(text, *p);
        else if constexpr (std::is_same_v<V, bool>) return parse_bool(text, *p);
        else { *p = text; return true; }
      },
      e.target);
  if (!ok) {
    error_ = fmt::format("{}: '{}' is not a valid value for {} ({})", origin, text, e.key, e.unit);
    return false;
  }
  e.origin = origin;
  return true;
}

std::string Config::default_file() const {
#ifdef TIKI_DEPLOY_DIR
  return std::string(TIKI_DEPLOY_DIR) + "/config/" + name_ + ".yaml";
#else
  return "deploy/config/" + name_ + ".yaml";
#endif
}

bool Config::load(int argc, char** argv) {
  std::vector<std::pair<std::string, std::string>> flags;
  std::optional<std::string> file;
  for (int k = 1; k < argc; ++k) {
    std::string a = argv[k];
    if (a == "--help" || a == "-h") { help_ = true; continue; }
    if (a == "--print_config" || a == "--print-config") { print_ = true; continue; }
    if (a == "--print_defaults" || a == "--print-defaults") { defaults_ = true; continue; }
    if (a.rfind("--", 0) != 0) {
      error_ = "unexpected argument '" + a + "' (flags are --name=value)";
      return false;
    }
    std::string key = a.substr(2), value;
    if (auto eq = key.find('='); eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    } else if (k + 1 < argc && std::string(argv[k + 1]).rfind("--", 0) != 0) {
      value = argv[++k];
    } else {
      value = "true";  // a bare --flag sets a boolean
    }
    std::replace(key.begin(), key.end(), '-', '_');
    if (key == "config") file = value;
    else flags.emplace_back(key, value);
  }
  if (help_ || defaults_) return true;

  file_ = file ? *file : default_file();
  if (file || std::filesystem::exists(file_)) {
    if (!apply_file(file_)) return false;
  } else {
    file_.clear();
  }
  if (!profile_key_.empty()) {
    // The profile the flags name, else the file's (or the default).
    Entry* e = find(profile_key_);
    std::string name = *std::get<std::string*>(e->target);
    for (const auto& [key, value] : flags) {
      if (key == profile_key_) name = value;
    }
    if (!name.empty()) {
      const std::string path = name.find('/') != std::string::npos ? name : profile_dir_ + "/" + name + ".yaml";
      if (!std::filesystem::exists(path)) {
        error_ = profile_key_ + ": no profile " + path;
        return false;
      }
      if (!apply_file(path, profile_key_)) return false;
    }
  }
  for (const auto& [key, value] : flags) {
    Entry* e = find(key);
    if (e == nullptr) {
      error_ = "unknown flag --" + key + " (see --help)";
      return false;
    }
    if (!set(*e, value, "--" + key)) return false;
  }
  return true;
}

void Config::profile(const std::string& key, const std::string& dir) {
  Entry* e = find(key);
  if (e == nullptr || !std::holds_alternative<std::string*>(e->target)) {
    throw std::logic_error("profile " + key + ": declare it as a string parameter first");
  }
  profile_key_ = key;
  profile_dir_ = dir;
}

bool Config::apply_file(const std::string& path, const std::string& skip) {
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root || root.IsNull()) return true;
    if (!root.IsMap()) {
      error_ = path + ": expected a map of parameter: value";
      return false;
    }
    for (const auto& kv : root) {
      const auto key = kv.first.as<std::string>();
      Entry* e = find(key);
      if (e == nullptr || key == skip) {
        error_ = path + ": " + (e == nullptr ? "unknown parameter '" : "may not set '") + key + "' (see --help)";
        return false;
      }
      if (!kv.second.IsScalar()) {
        error_ = path + ": " + key + " must be a single value";
        return false;
      }
      if (!set(*e, kv.second.as<std::string>(), path)) return false;
    }
  } catch (const YAML::Exception& ex) {
    error_ = path + ": " + ex.what();
    return false;
  }
  return true;
}

std::string Config::help() const {
  std::ostringstream o;
  o << "tiki-" << name_ << ": " << summary_ << "\n\n"
    << "Usage: tiki-" << name_ << " [--config FILE] [--name=value ...]\n"
    << "Parameters come from " << default_file() << " (or --config FILE), then the flags.\n"
    << "--print_config prints the values in effect and exits; --print_defaults prints the\n"
    << "shipped file (" << name_ << ".yaml) these declarations make.\n\n";
  for (const auto& e : entries_) {
    o << fmt::format("  --{:<24} {} [{}; default {}{}]\n", e->key, e->meaning,
                     e->unit.empty() ? "-" : e->unit,
                     e->default_text.empty() ? "\"\"" : e->default_text, e->live ? "; live" : "");
  }
  return o.str();
}

std::string Config::dump() const {
  std::ostringstream o;
  for (const auto& e : entries_) {
    std::string v = std::visit([](auto* p) { return text_of(*p); }, e->target);
    o << fmt::format("{}: {}  # {}, default {}: {}{}{}\n", e->key, v.empty() ? "\"\"" : v,
                     e->unit.empty() ? "-" : e->unit,
                     e->default_text.empty() ? "\"\"" : e->default_text, e->meaning,
                     e->live ? " (live)" : "",
                     e->origin == "default" ? "" : " [from " + e->origin + "]");
  }
  return o.str();
}

std::string Config::file_text() const {
  std::ostringstream o;
  o << "# tiki-" << name_ << ": " << summary_ << ".\n"
    << "# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.\n"
    << "# Made from the declarations (tiki-" << name_ << " --print_defaults); a test checks they agree.\n";
  for (const auto& e : entries_) {
    std::string v = e->default_text.empty() ? "\"\"" : e->default_text;
#ifdef TIKI_DEPLOY_DIR
    // A path inside this checkout is written relative to deploy/, as it differs per machine.
    if (const std::string dir = TIKI_DEPLOY_DIR; v.rfind(dir, 0) == 0) v = "<deploy>" + v.substr(dir.size());
#endif
    const bool comment = e->per_process || v.rfind("<deploy>", 0) == 0;
    o << fmt::format("{}{}: {}  # {}: {}{}\n", comment ? "# " : "", e->key, v,
                     e->unit.empty() ? "-" : e->unit, e->meaning, e->live ? " (live)" : "");
  }
  return o.str();
}

void Config::per_process(const std::string& key) {
  Entry* e = find(key);
  if (e == nullptr) throw std::logic_error("per_process for unknown parameter " + key);
  e->per_process = true;
}

bool Config::set_live(const std::string& key, const std::string& text, std::string* why) {
  Entry* e = find(key);
  auto fail = [&](std::string w) {
    if (why != nullptr) *why = std::move(w);
    return false;
  };
  if (e == nullptr) return fail("unknown parameter");
  if (!e->live) return fail("not a live parameter");
  const std::string saved_error = error_;
  if (!set(*e, text, "system/parameter")) {
    std::string w = error_;
    error_ = saved_error;
    return fail(w);
  }
  for (auto& w : e->watchers) w();
  return true;
}

void Config::on_change(const std::string& key, std::function<void()> fn) {
  Entry* e = find(key);
  if (e == nullptr) throw std::logic_error("on_change for unknown parameter " + key);
  e->watchers.push_back(std::move(fn));
}

}  // namespace tiki
