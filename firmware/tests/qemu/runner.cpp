// The firmware's cases on the emulated Cortex-M7 (qemu-system-arm -M mps2-an500 -semihosting):
// runs every case of the linked tables, prints each result over semihosting and exits with the
// number of failed cases as QEMU's exit code, so ctest sees a failure.
#include "semihost.hpp"
#include "testkit.hpp"

namespace tiki::fw::test {

void print_measure(const char* what, double value) {
  Text t;
  t << "measured: " << what << " " << value << "\n";
  semihost::write(t.c_str());
}
void print_note(const char* text) {
  semihost::write(text);
  semihost::write("\n");
}

}  // namespace tiki::fw::test

namespace {

using namespace tiki::fw::test;

void report(const char* file, int line, const char* message) {
  Text t;
  t << file << ":" << static_cast<long long>(line) << ": " << message << "\n";
  tiki::fw::semihost::write(t.c_str());
}

int run(const Case* cases, int n, int& passed) {
  int failed = 0;
  for (int i = 0; i < n; ++i) {
    Context ctx(report);
    cases[i].run(ctx);
    Text t;
    t << (ctx.failures() == 0 ? "[  OK  ] " : "[ FAIL ] ") << cases[i].suite << "."
      << cases[i].name << "\n";
    tiki::fw::semihost::write(t.c_str());
    if (ctx.failures() == 0) {
      ++passed;
    } else {
      ++failed;
    }
  }
  return failed;
}

}  // namespace

extern "C" int tiki_fw_main() {
  int passed = 0;
  int failed = 0;
#ifdef TIKI_FW_PROTOCOL_CASES
  failed += run(kProtocolCases, kProtocolCaseCount, passed);
#endif
#ifdef TIKI_FW_CORE_CASES
  failed += run(kCoreCases, kCoreCaseCount, passed);
#endif
  Text t;
  t << "cortex-m7 (qemu mps2-an500): " << static_cast<long long>(passed) << " passed, "
    << static_cast<long long>(failed) << " failed\n";
  tiki::fw::semihost::write(t.c_str());
  return failed;
}
