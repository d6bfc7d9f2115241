// tiki-physics-file: prints the physics file the declarations make (deploy/config/physics.yaml);
// deploy/config-files.sh uses it to check or rewrite the shipped file.
#include <cstdio>

#include "tiki/common/physics.hpp"

int main() {
  std::fputs(tiki::physics_file_text().c_str(), stdout);
  return 0;
}
