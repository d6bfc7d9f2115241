// A stack file (deploy/stacks/*.yaml, format in deploy/stacks/README.md): the processes tiki-launch
// starts and supervises. Parsing is strict (unknown keys are errors) so a typo never passes silently.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tiki::launch {

// A stack file that cannot be used; what() names the file, the line and what is wrong.
class StackError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ProcessSpec {
  std::string name;                         // unique in the stack; passed as --instance
  std::string program;                      // as written in the stack file
  std::vector<std::string> args;            // without --instance (the launcher adds it)
  std::map<std::string, std::string> env;   // added to the launcher's environment
  bool restart = true;
  bool ends_stack = false;                  // its normal end (exit code 0) stops the whole stack
  std::uint32_t domain = 0;                 // from its --domain flag (default 0)
  std::string path;                         // the executable, once resolved (resolve_programs)
};

struct Stack {
  std::string name;
  std::string file;  // where it came from ("" when parsed from text)
  std::vector<ProcessSpec> processes;
  std::set<std::uint32_t> domains() const;  // every DDS domain a process of the stack is on
};

// Parses a stack from YAML text; origin names it in error messages. Throws StackError.
Stack parse_stack(const std::string& yaml_text, const std::string& origin = "stack");
// Reads and parses a stack file. Throws StackError.
Stack load_stack(const std::string& path);

// The --domain a process's arguments select ("--domain=N" or "--domain N"; 0 when absent).
// Throws StackError when the value is not a DDS domain id.
std::uint32_t domain_of(const std::vector<std::string>& args);

// Adds arguments to processes of the stack from the command line, so that a run can change a
// process without another copy of the stack file: "NAME:ARG ARG...", several separated by ';'
// (e.g. "gc:--half_s=60 --half_time_s=10"). Throws StackError for an unknown process or an
// argument the stack may not set (--instance).
void append_args(Stack& stack, const std::string& spec);

// Leaves processes of the stack out for this run, by name, comma-separated (e.g. "sim": another
// simulator stands in for tiki-sim). Throws StackError for an unknown process or when none would be
// left.
void leave_out(Stack& stack, const std::string& names);

// Finds each process's executable: an absolute path as it is; a path with a '/' relative to the
// stack file's folder; a bare name next to tiki-launch (self_dir), else on PATH. Throws StackError
// naming every program that was not found.
void resolve_programs(Stack& stack, const std::string& self_dir);

}  // namespace tiki::launch
