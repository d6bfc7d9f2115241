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
  std::string default_text;
  std::string origin = "default";
  std::variant<Param<double>*, Param<int>*, Param<bool>*, Param<std::string>*> target;
  std::unique_ptr<Param<double>> d;
  std::unique_ptr<Param<int>> i;
  std::unique_ptr<Param<bool>> b;
  std::unique_ptr<Param<std::string>> s;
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

std::string current_text(const Config::Param<double>& p) { return fmt_double(p()); }
std::string current_text(const Config::Param<int>& p) { return std::to_string(p()); }
std::string current_text(const Config::Param<bool>& p) { return p() ? "true" : "false"; }
std::string current_text(const Config::Param<std::string>& p) { return p(); }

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

Config::Param<double>& Config::add(const std::string& key, double def, const std::string& unit,
                                   const std::string& meaning, bool live) {
  Entry& e = declare(key, unit, meaning, live);
  e.d = std::make_unique<Param<double>>();
  e.d->value_ = def;
  e.target = e.d.get();
  e.default_text = fmt_double(def);
  return *e.d;
}
Config::Param<int>& Config::add(const std::string& key, int def, const std::string& unit,
                                const std::string& meaning, bool live) {
  Entry& e = declare(key, unit, meaning, live);
  e.i = std::make_unique<Param<int>>();
  e.i->value_ = def;
  e.target = e.i.get();
  e.default_text = std::to_string(def);
  return *e.i;
}
Config::Param<bool>& Config::add(const std::string& key, bool def, const std::string& unit,
                                 const std::string& meaning, bool live) {
  Entry& e = declare(key, unit, meaning, live);
  e.b = std::make_unique<Param<bool>>();
  e.b->value_ = def;
  e.target = e.b.get();
  e.default_text = def ? "true" : "false";
  return *e.b;
}
Config::Param<std::string>& Config::add(const std::string& key, const std::string& def,
                                        const std::string& unit, const std::string& meaning,
                                        bool live) {
  Entry& e = declare(key, unit, meaning, live);
  e.s = std::make_unique<Param<std::string>>();
  e.s->value_ = def;
  e.target = e.s.get();
  e.default_text = def;
  return *e.s;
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
        using P = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<P, Param<double>>) return parse_double(text, p->value_);
        else if constexpr (std::is_same_v<P, Param<int>>) return parse_int(text, p->value_);
        else if constexpr (std::is_same_v<P, Param<bool>>) return parse_bool(text, p->value_);
        else { p->value_ = text; return true; }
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
  if (help_) return true;

  file_ = file ? *file : default_file();
  if (file || std::filesystem::exists(file_)) {
    try {
      YAML::Node root = YAML::LoadFile(file_);
      if (root && !root.IsNull()) {
        if (!root.IsMap()) {
          error_ = file_ + ": expected a map of parameter: value";
          return false;
        }
        for (const auto& kv : root) {
          const auto key = kv.first.as<std::string>();
          Entry* e = find(key);
          if (e == nullptr) {
            error_ = file_ + ": unknown parameter '" + key + "' (see --help)";
            return false;
          }
          if (!kv.second.IsScalar()) {
            error_ = file_ + ": " + key + " must be a single value";
            return false;
          }
          if (!set(*e, kv.second.as<std::string>(), file_)) return false;
        }
      }
    } catch (const YAML::Exception& ex) {
      error_ = file_ + ": " + ex.what();
      return false;
    }
  } else {
    file_.clear();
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

std::string Config::help() const {
  std::ostringstream o;
  o << "tiki-" << name_ << ": " << summary_ << "\n\n"
    << "Usage: tiki-" << name_ << " [--config FILE] [--name=value ...]\n"
    << "Parameters come from " << default_file() << " (or --config FILE), then the flags.\n"
    << "--print_config prints the values in effect and exits.\n\n";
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
    std::string v = std::visit([](auto* p) { return current_text(*p); }, e->target);
    o << fmt::format("{}: {}  # {}, default {}: {}{}{}\n", e->key, v.empty() ? "\"\"" : v,
                     e->unit.empty() ? "-" : e->unit,
                     e->default_text.empty() ? "\"\"" : e->default_text, e->meaning,
                     e->live ? " (live)" : "",
                     e->origin == "default" ? "" : " [from " + e->origin + "]");
  }
  return o.str();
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
