// The firmware's framework-free cases (protocol_cases.cpp, core_cases.cpp) as GoogleTest tests on
// the host: one test per case, named Suite_Name, failures reported at the case's file and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "testkit.hpp"

namespace tiki::fw::test {

void print_measure(const char* what, double value) {
  std::printf("measured: %s %.3f\n", what, value);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}
void print_note(const char* text) { std::printf("%s\n", text); }

namespace {

void report(const char* file, int line, const char* message) {
  ADD_FAILURE_AT(file, line) << message;
}

std::vector<const Case*> cases(const Case* table, int n) {
  std::vector<const Case*> out;
  for (int i = 0; i < n; ++i) out.push_back(&table[i]);
  return out;
}

std::string name_of(const ::testing::TestParamInfo<const Case*>& info) {
  return std::string(info.param->suite) + "_" + info.param->name;
}

class FirmwareCase : public ::testing::TestWithParam<const Case*> {};

TEST_P(FirmwareCase, Passes) {
  Context ctx(report);
  GetParam()->run(ctx);
  EXPECT_EQ(ctx.failures(), 0);
}

#ifdef TIKI_FW_PROTOCOL_CASES
INSTANTIATE_TEST_SUITE_P(Protocol, FirmwareCase,
                         ::testing::ValuesIn(cases(kProtocolCases, kProtocolCaseCount)), name_of);
#endif
#ifdef TIKI_FW_CORE_CASES
INSTANTIATE_TEST_SUITE_P(Core, FirmwareCase,
                         ::testing::ValuesIn(cases(kCoreCases, kCoreCaseCount)), name_of);
#endif

}  // namespace
}  // namespace tiki::fw::test
