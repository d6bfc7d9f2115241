// The league's log format byte for byte, read back, and a damaged tail.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "files.hpp"
#include "tiki/record/log_file.hpp"

using namespace tiki::record;

namespace {

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(LogFile, HeaderAndMessagesAreTheLeaguesBigEndianLayout) {
  tiki::test::TempDir dir;
  const std::string path = dir.path + "/a.log";
  {
    LogWriter w(path);
    const std::vector<std::uint8_t> data{0xaa, 0xbb, 0xcc};
    w.write(0x0102030405060708, MessageType::Vision2014, data);
    w.close();
  }
  const std::vector<std::uint8_t> want{'S', 'S', 'L', '_', 'L', 'O', 'G', '_', 'F', 'I', 'L', 'E',
                                       0, 0, 0, 1,                      // version 1
                                       1, 2, 3, 4, 5, 6, 7, 8,          // receive time, ns
                                       0, 0, 0, 4,                      // MESSAGE_SSL_VISION_2014
                                       0, 0, 0, 3,                      // size
                                       0xaa, 0xbb, 0xcc};
  EXPECT_EQ(file_bytes(path), want);
}

TEST(LogFile, WhatIsWrittenIsReadBackInOrder) {
  tiki::test::TempDir dir;
  const std::string path = dir.path + "/a.log";
  LogWriter w(path);
  for (int i = 0; i < 100; ++i) {
    const std::vector<std::uint8_t> data(static_cast<std::size_t>(i), static_cast<std::uint8_t>(i));
    w.write(1'800'000'000'000'000'000 + i * 16'666'667LL, i % 10 == 0 ? MessageType::Refbox2013 : MessageType::Vision2014, data);
  }
  w.close();
  LogReader r(path);
  int n = 0;
  while (auto m = r.next()) {
    EXPECT_EQ(m->t_ns, 1'800'000'000'000'000'000 + n * 16'666'667LL);
    EXPECT_EQ(m->type, n % 10 == 0 ? MessageType::Refbox2013 : MessageType::Vision2014);
    EXPECT_EQ(m->data, std::vector<std::uint8_t>(static_cast<std::size_t>(n), static_cast<std::uint8_t>(n)));
    ++n;
  }
  EXPECT_EQ(n, 100);
  EXPECT_FALSE(r.damaged());
}

TEST(LogFile, ADamagedTailIsReportedAndTheRestStaysReadable) {
  tiki::test::TempDir dir;
  const std::string path = dir.path + "/a.log";
  std::uint64_t whole = 0;
  {
    LogWriter w(path);
    const std::vector<std::uint8_t> data(50, 7);
    for (int i = 0; i < 10; ++i) w.write(i, MessageType::Vision2014, data);
    whole = w.bytes();
    w.close();
  }
  // A recorder killed in the middle of its last message: 20 of its 66 bytes are missing.
  std::filesystem::resize_file(path, whole - 20);
  LogReader r(path);
  int n = 0;
  while (r.next()) ++n;
  EXPECT_EQ(n, 9);
  EXPECT_TRUE(r.damaged());
  EXPECT_EQ(r.offset(), 16u + 9u * 66u) << "where the damage begins";

  // A size no datagram has (a file that is not what it says): read up to there.
  {
    std::FILE* f = std::fopen(path.c_str(), "r+b");
    std::fseek(f, 16 + 66 * 3 + 12, SEEK_SET);
    const std::uint8_t huge[4] = {0x7f, 0xff, 0xff, 0xff};
    std::fwrite(huge, 1, 4, f);
    std::fclose(f);
  }
  LogReader r2(path);
  n = 0;
  while (r2.next()) ++n;
  EXPECT_EQ(n, 3);
  EXPECT_TRUE(r2.damaged());
}

TEST(LogFile, AFileWithoutTheHeaderIsRefused) {
  tiki::test::TempDir dir;
  const std::string path = dir.path + "/not.log";
  std::ofstream(path) << "just text, no log";
  EXPECT_THROW(LogReader{path}, std::runtime_error);
  EXPECT_THROW(LogReader{dir.path + "/missing.log"}, std::runtime_error);
}
