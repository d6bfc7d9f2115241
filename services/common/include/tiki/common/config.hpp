// Service configuration: parameters declared in code (name, unit, default, meaning, live or not),
// loaded from the service's YAML file under deploy/config, then overridden by command-line flags
// (--name=value or --name value). `--help` lists them all. Unknown names are an error, so a typo
// never passes silently. Live parameters can also change at run time (system/parameter).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tiki {

// A parameter value a service cannot work with, thrown from its set-up: exit code 2 (so is any
// std::invalid_argument a library throws on bad settings).
struct ConfigError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class Config {
 public:
  template <class T>
  class Param {
   public:
    const T& operator()() const { return value_; }
    const T& get() const { return value_; }

   private:
    friend class Config;
    T value_{};
  };

  // name: the service kind ("vision"); summary: one line for --help.
  Config(std::string name, std::string summary);
  ~Config();
  Config(const Config&) = delete;
  Config& operator=(const Config&) = delete;

  Param<double>& add(const std::string& key, double def, const std::string& unit,
                     const std::string& meaning, bool live = false);
  Param<int>& add(const std::string& key, int def, const std::string& unit,
                  const std::string& meaning, bool live = false);
  Param<bool>& add(const std::string& key, bool def, const std::string& unit,
                   const std::string& meaning, bool live = false);
  Param<std::string>& add(const std::string& key, const std::string& def, const std::string& unit,
                          const std::string& meaning, bool live = false);
  Param<std::string>& add(const std::string& key, const char* def, const std::string& unit,
                          const std::string& meaning, bool live = false) {
    return add(key, std::string(def), unit, meaning, live);
  }

  // Declares a parameter whose value lives in `field` (a settings struct's member): its current
  // value is the default, loading and live updates write it. The one way to declare a setting
  // that a part's struct already holds, so the default is written once. `field` must outlive
  // the Config.
  void bind(const std::string& key, double& field, const std::string& unit,
            const std::string& meaning, bool live = false);
  void bind(const std::string& key, int& field, const std::string& unit,
            const std::string& meaning, bool live = false);
  void bind(const std::string& key, bool& field, const std::string& unit,
            const std::string& meaning, bool live = false);
  void bind(const std::string& key, std::string& field, const std::string& unit,
            const std::string& meaning, bool live = false);

  // Parameter `key` (a string declared before) names a profile: a YAML file of values for other
  // parameters of this process, `dir`/<value>.yaml (or the value itself when it is a path, with a
  // '/' in it); its values go over the config file's and under the flags. Empty: none.
  void profile(const std::string& key, const std::string& dir);

  // Loads the YAML file (--config FILE, else deploy/config/<name>.yaml when it exists), the
  // profile it or a flag names (profile()), and the flags. Returns false with `error()` set on a bad file, an unknown name or an unparsable value;
  // `help_requested()` when --help was given (print `help()` and exit 0).
  bool load(int argc, char** argv);
  bool help_requested() const { return help_; }
  // --print_config: print dump() and exit 0 (also checks the file loads).
  bool print_requested() const { return print_; }
  // --print_defaults: print file_text() and exit 0 (no file is read).
  bool defaults_requested() const { return defaults_; }
  const std::string& error() const { return error_; }
  std::string help() const;
  // The effective values as YAML, with their units and meanings as comments.
  std::string dump() const;
  // The shipped file (deploy/config/<name>.yaml): every default, with its unit and meaning. A
  // default that differs per process or per checkout is written as a comment.
  std::string file_text() const;
  void per_process(const std::string& key);

  // A live update (from system/parameter): false when the name is unknown, not live, or the text
  // does not parse. Calls the watcher of that parameter on success.
  bool set_live(const std::string& key, const std::string& text, std::string* why = nullptr);
  void on_change(const std::string& key, std::function<void()> fn);

  const std::string& name() const { return name_; }
  const std::string& config_file() const { return file_; }
  std::string default_file() const;

 private:
  struct Entry;
  template <class T>
  Param<T>& add_param(const std::string& key, T def, const std::string& unit,
                      const std::string& meaning, bool live);
  template <class T>
  void bind_value(const std::string& key, T& field, const std::string& unit,
                  const std::string& meaning, bool live);
  Entry* find(const std::string& key);
  const Entry* find(const std::string& key) const;
  bool set(Entry& e, const std::string& text, const std::string& origin);
  // Every parameter: value of a YAML file (origin: its path); `skip`: a key it may not set.
  bool apply_file(const std::string& path, const std::string& skip = "");
  Entry& declare(const std::string& key, const std::string& unit, const std::string& meaning,
                 bool live);

  std::string name_;
  std::string summary_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::string file_;
  std::string profile_key_, profile_dir_;
  std::string error_;
  bool help_ = false;
  bool print_ = false;
  bool defaults_ = false;
};

}  // namespace tiki
