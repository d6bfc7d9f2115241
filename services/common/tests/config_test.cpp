// Config: defaults, the YAML file, flags over the file, strictness about names and values, live
// updates, and the --help listing.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "files.hpp"
#include "tiki/common/config.hpp"

using tiki::Config;

namespace {


bool load(Config& c, std::vector<std::string> args) {
  args.insert(args.begin(), "tiki-test");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return c.load(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST(Config, FileThenFlags) {
  Config c("test", "a test service");
  auto& rate = c.add("rate_hz", 60.0, "Hz", "how often");
  auto& name = c.add("group", "224.5.23.2", "IPv4", "where");
  auto& count = c.add("count", 3, "-", "how many");
  auto& on = c.add("on", false, "-", "whether");
  const auto file = tiki::test::write_temp_file("rate_hz: 75  # Hz\ngroup: 224.5.23.9\ncount: 4\n");
  ASSERT_TRUE(load(c, {"--config", file, "--count=9", "--on"})) << c.error();
  EXPECT_DOUBLE_EQ(rate(), 75.0);
  EXPECT_EQ(name(), "224.5.23.9");
  EXPECT_EQ(count(), 9);  // the flag wins over the file
  EXPECT_TRUE(on());
  EXPECT_NE(c.dump().find("rate_hz: 75  # Hz, default 60: how often [from " + file + "]"),
            std::string::npos);
  std::remove(file.c_str());
}

// A profile (a file of values a parameter names) goes over the config file and under the flags;
// the flags may name another; one that does not exist, or sets the profile itself, is an error.
TEST(Config, AProfileGoesOverTheFileAndUnderTheFlags) {
  const std::string dir = "/tmp/tiki-config-profiles-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/Rough.yaml") << "noise: 0.5\nloss: 0.1\n";
  std::ofstream(dir + "/Bad.yaml") << "realism: Rough\n";
  const auto file = tiki::test::write_temp_file("noise: 0.2\nloss: 0.3\nrate: 7\nrealism: Rough\n");
  struct Values {
    double noise = 0, loss = 0, rate = 1;
    std::string realism = "None";
  };
  auto make = [&](Config& c, Values& v) {
    c.bind("noise", v.noise, "m", "noise");
    c.bind("loss", v.loss, "-", "loss");
    c.bind("rate", v.rate, "Hz", "rate");
    c.bind("realism", v.realism, "-", "profile");
    c.profile("realism", dir);
  };
  {
    Config c("test", "profiles");
    Values v;
    make(c, v);
    ASSERT_TRUE(load(c, {"--config", file, "--loss=0.05"})) << c.error();
    EXPECT_DOUBLE_EQ(v.noise, 0.5);  // the profile over the file
    EXPECT_DOUBLE_EQ(v.loss, 0.05);  // the flag over the profile
    EXPECT_DOUBLE_EQ(v.rate, 7.0);   // the file where the profile says nothing
  }
  for (const char* bad : {"--realism=Missing", "--realism=Bad"}) {
    Config c("test", "profiles");
    Values v;
    make(c, v);
    EXPECT_FALSE(load(c, {"--config", file, bad})) << bad;
    EXPECT_NE(c.error().find("realism"), std::string::npos) << c.error();
  }
  std::filesystem::remove_all(dir);
  std::remove(file.c_str());
}

TEST(Config, UnknownNamesAndBadValuesAreErrors) {
  {
    Config c("test", "t");
    c.add("rate_hz", 60.0, "Hz", "how often");
    EXPECT_FALSE(load(c, {"--rate-hz=abc"}));
    EXPECT_NE(c.error().find("rate_hz"), std::string::npos);
  }
  {
    Config c("test", "t");
    c.add("rate_hz", 60.0, "Hz", "how often");
    EXPECT_FALSE(load(c, {"--rate_hx=5"}));
    EXPECT_NE(c.error().find("unknown flag --rate_hx"), std::string::npos);
  }
  {
    Config c("test", "t");
    c.add("rate_hz", 60.0, "Hz", "how often");
    const auto file = tiki::test::write_temp_file("rate: 5\n");
    EXPECT_FALSE(load(c, {"--config=" + file}));
    EXPECT_NE(c.error().find("unknown parameter 'rate'"), std::string::npos);
    std::remove(file.c_str());
  }
  {
    Config c("test", "t");
    EXPECT_FALSE(load(c, {"--config=/nonexistent/file.yaml"}));
  }
}

TEST(Config, LiveParametersOnly) {
  Config c("test", "t");
  auto& gain = c.add("gain", 2.0, "1/s", "how hard", true);
  auto& port = c.add("port", 10020, "UDP port", "where");
  ASSERT_TRUE(load(c, {}));
  int calls = 0;
  c.on_change("gain", [&] { calls++; });
  std::string why;
  EXPECT_TRUE(c.set_live("gain", "3.5", &why));
  EXPECT_DOUBLE_EQ(gain(), 3.5);
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(c.set_live("port", "1", &why));
  EXPECT_EQ(why, "not a live parameter");
  EXPECT_EQ(port(), 10020);
  EXPECT_FALSE(c.set_live("gain", "1.5x", &why));
  EXPECT_DOUBLE_EQ(gain(), 3.5);  // a half-parsable value changes nothing
  EXPECT_FALSE(c.set_live("nope", "1", &why));
}

TEST(Config, HelpListsEveryParameter) {
  Config c("test", "does testing");
  c.add("rate_hz", 60.0, "Hz", "how often", true);
  c.add("group", "224.5.23.2", "IPv4", "where");
  ASSERT_TRUE(load(c, {"--help"}));
  EXPECT_TRUE(c.help_requested());
  const std::string h = c.help();
  EXPECT_NE(h.find("tiki-test: does testing"), std::string::npos);
  EXPECT_NE(h.find("--rate_hz"), std::string::npos);
  EXPECT_NE(h.find("[Hz; default 60; live]"), std::string::npos);
  EXPECT_NE(h.find("[IPv4; default 224.5.23.2]"), std::string::npos);
}

// A bound field is the parameter: its value is the default; the file, the flags and live updates
// write into it, and the shipped file is made from the declaration.
TEST(Config, BoundFieldsAreTheParameters) {
  struct Settings {
    double gain = 2.5;
    int steps = 7;
    bool loud = false;
    std::string mode = "fast";
  } s;
  Config c("test", "a test service");
  c.bind("gain", s.gain, "1/s", "position gain", true);
  c.bind("steps", s.steps, "-", "how many steps");
  c.bind("loud", s.loud, "-", "whether to log more");
  c.bind("mode", s.mode, "-", "fast or careful");
  c.add("path", std::string(TIKI_DEPLOY_DIR) + "/config/x.yaml", "path", "a file of this checkout");
  c.add("who", "test", "-", "differs per process");
  c.per_process("who");
  EXPECT_EQ(c.file_text(),
            "# tiki-test: a test service.\n"
            "# Every parameter: value  # unit: meaning. Flags (--name=value) override this file.\n"
            "# Made from the declarations (tiki-test --print_defaults); a test checks they agree.\n"
            "gain: 2.5  # 1/s: position gain (live)\n"
            "steps: 7  # -: how many steps\n"
            "loud: false  # -: whether to log more\n"
            "mode: fast  # -: fast or careful\n"
            "# path: <deploy>/config/x.yaml  # path: a file of this checkout\n"
            "# who: test  # -: differs per process\n");
  const auto file = tiki::test::write_temp_file("steps: 9\nmode: careful\n");
  ASSERT_TRUE(load(c, {"--config", file, "--loud"})) << c.error();
  std::remove(file.c_str());
  EXPECT_EQ(s.steps, 9);
  EXPECT_EQ(s.mode, "careful");
  EXPECT_TRUE(s.loud);
  EXPECT_DOUBLE_EQ(s.gain, 2.5);
  int changes = 0;
  c.on_change("gain", [&] { ++changes; });
  EXPECT_TRUE(c.set_live("gain", "3.5"));
  EXPECT_DOUBLE_EQ(s.gain, 3.5);
  EXPECT_EQ(changes, 1);
  EXPECT_FALSE(c.set_live("steps", "3"));  // not live
  EXPECT_FALSE(c.set_live("gain", "fast"));
  EXPECT_DOUBLE_EQ(s.gain, 3.5);  // a bad value leaves the field as it was
  EXPECT_NE(c.dump().find("gain: 3.5  # 1/s, default 2.5: position gain (live) [from system/parameter]"),
            std::string::npos);
  EXPECT_THROW(c.bind("gain", s.gain, "1/s", "twice"), std::logic_error);
}

// --print_defaults reads no file: it answers even where the shipped file would not load.
TEST(Config, PrintDefaultsReadsNoFile) {
  Config c("test", "a test service");
  c.add("rate_hz", 60.0, "Hz", "how often");
  const auto file = tiki::test::write_temp_file("nonsense: 1\n");
  ASSERT_TRUE(load(c, {"--config", file, "--print_defaults"})) << c.error();
  std::remove(file.c_str());
  EXPECT_TRUE(c.defaults_requested());
}
