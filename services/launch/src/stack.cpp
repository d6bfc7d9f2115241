#include "tiki/launch/stack.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <optional>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace tiki::launch {

namespace fs = std::filesystem;

namespace {

// The instance field of system/status holds 31 characters; names also become log file names.
constexpr std::size_t kMaxName = 31;
constexpr std::uint32_t kMaxDomain = 232;  // the highest DDS domain id the RTPS port mapping allows

[[noreturn]] void fail(const std::string& origin, const YAML::Node& at, const std::string& what) {
  const auto m = at.Mark();
  if (m.line >= 0) throw StackError(fmt::format("{}:{}: {}", origin, m.line + 1, what));
  throw StackError(fmt::format("{}: {}", origin, what));
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > kMaxName || n[0] == '.' || n[0] == '-') return false;
  for (char c : n) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

std::string scalar(const std::string& origin, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(origin, n, what + " must be a single value");
  return n.as<std::string>();
}

bool boolean(const std::string& origin, const YAML::Node& n, const std::string& what) {
  const std::string t = scalar(origin, n, what);
  if (t == "true" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "no" || t == "off") return false;
  fail(origin, n, fmt::format("{} must be true or false, not '{}'", what, t));
}

ProcessSpec parse_process(const std::string& origin, const YAML::Node& node, std::size_t index) {
  const std::string where = fmt::format("processes[{}]", index);
  if (!node.IsMap()) fail(origin, node, where + " must be a map (name, program, args, ...)");
  ProcessSpec p;
  bool has_name = false, has_program = false;
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "name") {
      p.name = scalar(origin, v, where + ".name");
      has_name = true;
    } else if (key == "program") {
      p.program = scalar(origin, v, where + ".program");
      has_program = true;
    } else if (key == "args") {
      if (!v.IsSequence()) fail(origin, v, where + ".args must be a list of strings");
      for (const auto& a : v) p.args.push_back(scalar(origin, a, where + ".args entry"));
    } else if (key == "env") {
      if (!v.IsMap()) fail(origin, v, where + ".env must be a map of NAME: value");
      for (const auto& e : v) {
        p.env[e.first.as<std::string>()] = scalar(origin, e.second, where + ".env value");
      }
    } else if (key == "restart") {
      p.restart = boolean(origin, v, where + ".restart");
    } else if (key == "ends_stack") {
      p.ends_stack = boolean(origin, v, where + ".ends_stack");
    } else {
      fail(origin, kv.first,
           fmt::format("{}: unknown key '{}' (known: name, program, args, env, restart, ends_stack)",
                       where, key));
    }
  }
  if (!has_name) fail(origin, node, where + ": missing 'name'");
  const std::string label = fmt::format("{} ({})", where, p.name);
  if (!valid_name(p.name)) {
    fail(origin, node,
         fmt::format("{}: name '{}' must be 1-{} characters of A-Z a-z 0-9 _ - . (it becomes the "
                     "instance name and the log file name)",
                     where, p.name, kMaxName));
  }
  if (!has_program || p.program.empty()) fail(origin, node, label + ": missing 'program'");
  for (const auto& a : p.args) {
    if (a == "--instance" || a.rfind("--instance=", 0) == 0) {
      fail(origin, node, label + ": args must not set --instance: the process name is its instance");
    }
  }
  try {
    p.domain = domain_of(p.args);
  } catch (const StackError& e) {
    fail(origin, node, label + ": " + e.what());
  }
  return p;
}

}  // namespace

std::set<std::uint32_t> Stack::domains() const {
  std::set<std::uint32_t> d;
  for (const auto& p : processes) d.insert(p.domain);
  return d;
}

void append_args(Stack& stack, const std::string& spec) {
  std::stringstream groups(spec);
  std::string group;
  while (std::getline(groups, group, ';')) {
    if (group.find_first_not_of(' ') == std::string::npos) continue;
    group.erase(0, group.find_first_not_of(' '));
    const auto colon = group.find(':');
    const std::string name = group.substr(0, colon);
    auto p = std::find_if(stack.processes.begin(), stack.processes.end(),
                          [&](const ProcessSpec& q) { return q.name == name; });
    if (colon == std::string::npos || p == stack.processes.end()) {
      throw StackError(fmt::format("extra arguments '{}': no process '{}' in stack {} (NAME:ARG ARG...)",
                                   group, name, stack.name));
    }
    std::stringstream words(group.substr(colon + 1));
    std::string a;
    while (words >> a) {
      if (a == "--instance" || a.rfind("--instance=", 0) == 0) {
        throw StackError(fmt::format("extra arguments for {}: --instance is the process's name", name));
      }
      p->args.push_back(a);
    }
    p->domain = domain_of(p->args);
  }
}

void leave_out(Stack& stack, const std::string& names) {
  std::stringstream list(names);
  std::string name;
  while (std::getline(list, name, ',')) {
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (name.empty()) continue;
    const auto p = std::find_if(stack.processes.begin(), stack.processes.end(),
                                [&](const ProcessSpec& q) { return q.name == name; });
    if (p == stack.processes.end()) {
      throw StackError(fmt::format("leaving out '{}': no such process in stack {}", name, stack.name));
    }
    stack.processes.erase(p);
  }
  if (stack.processes.empty()) throw StackError(fmt::format("leaving out '{}' leaves stack {} empty", names, stack.name));
}

std::uint32_t domain_of(const std::vector<std::string>& args) {
  std::optional<std::string> text;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--domain=", 0) == 0) text = args[i].substr(9);
    else if (args[i] == "--domain") {
      if (i + 1 >= args.size()) throw StackError("--domain needs a value");
      text = args[++i];
    }
  }
  if (!text) return 0;
  std::uint32_t d = 0;
  const char* end = text->data() + text->size();
  auto r = std::from_chars(text->data(), end, d);
  if (r.ec != std::errc() || r.ptr != end || d > kMaxDomain) {
    throw StackError(fmt::format("--domain '{}' is not a DDS domain id (0-{})", *text, kMaxDomain));
  }
  return d;
}

Stack parse_stack(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw StackError(fmt::format("{}:{}: not valid YAML: {}", origin, e.mark.line + 1, e.msg));
  }
  if (!root.IsMap()) fail(origin, root, "a stack file is a map with 'name' and 'processes'");
  Stack s;
  YAML::Node procs;
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    if (key == "name") s.name = scalar(origin, kv.second, "name");
    else if (key == "processes") procs = kv.second;
    else fail(origin, kv.first, fmt::format("unknown key '{}' (known: name, processes)", key));
  }
  if (s.name.empty()) fail(origin, root, "missing 'name' (the stack's name)");
  if (!valid_name(s.name)) {
    fail(origin, root,
         fmt::format("stack name '{}' must be 1-{} characters of A-Z a-z 0-9 _ - .", s.name, kMaxName));
  }
  if (!procs || procs.IsNull()) fail(origin, root, "missing 'processes' (a list)");
  if (!procs.IsSequence() || procs.size() == 0) {
    fail(origin, procs, "'processes' must be a non-empty list");
  }
  std::size_t i = 0;
  for (const auto& n : procs) {
    ProcessSpec p = parse_process(origin, n, i++);
    for (const auto& q : s.processes) {
      if (q.name == p.name) fail(origin, n, fmt::format("duplicate process name '{}'", p.name));
    }
    s.processes.push_back(std::move(p));
  }
  return s;
}

Stack load_stack(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw StackError(fmt::format("{}: cannot read the stack file", path));
  std::stringstream text;
  text << in.rdbuf();
  Stack s = parse_stack(text.str(), path);
  s.file = path;
  return s;
}

void resolve_programs(Stack& stack, const std::string& self_dir) {
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
  };
  const fs::path stack_dir =
      stack.file.empty() ? fs::current_path() : fs::absolute(stack.file).parent_path();
  std::vector<std::string> missing;
  for (auto& p : stack.processes) {
    std::optional<fs::path> found;
    const fs::path prog(p.program);
    if (prog.is_absolute()) {
      if (executable(prog)) found = prog;
    } else if (p.program.find('/') != std::string::npos) {
      if (executable(stack_dir / prog)) found = (stack_dir / prog).lexically_normal();
    } else {
      if (!self_dir.empty() && executable(fs::path(self_dir) / prog)) {
        found = fs::path(self_dir) / prog;
      } else if (const char* path = std::getenv("PATH")) {
        std::stringstream dirs(path);
        std::string d;
        while (!found && std::getline(dirs, d, ':')) {
          if (!d.empty() && executable(fs::path(d) / prog)) found = fs::path(d) / prog;
        }
      }
    }
    if (found) {
      p.path = found->string();
    } else {
      missing.push_back(fmt::format("{}: program '{}' not found ({})", p.name, p.program,
                                    prog.is_absolute() ? "no such executable"
                                    : p.program.find('/') != std::string::npos
                                        ? "looked in " + stack_dir.string()
                                        : "looked next to tiki-launch in " + self_dir + " and on PATH"));
    }
  }
  if (!missing.empty()) {
    std::string msg = (stack.file.empty() ? std::string("stack") : stack.file) + ":";
    for (const auto& m : missing) msg += "\n  " + m;
    throw StackError(msg);
  }
}

}  // namespace tiki::launch
