// Files for tests: a temporary folder removed afterwards, a file's text, a temporary file.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tiki::test {

struct TempDir {
  TempDir() {
    char t[] = "/tmp/tiki-test-XXXXXX";
    path = mkdtemp(t);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path;
};

inline std::string read_file(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A new file under /tmp holding text; the caller removes it.
inline std::string write_temp_file(const std::string& text) {
  char name[] = "/tmp/tiki-test-XXXXXX";
  close(mkstemp(name));
  std::ofstream(name) << text;
  return name;
}

}  // namespace tiki::test
