// Wire text made valid UTF-8, and protobuf's own messages counted as bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ssl_gc_referee_message.pb.h"
#include "tiki/common/bad_input.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/utf8.hpp"

using namespace tiki;

TEST(Utf8, ValidTextIsKeptAndBadBytesEscaped) {
  EXPECT_EQ(valid_utf8("CenterCircle"), "CenterCircle");
  EXPECT_EQ(valid_utf8("Müller ⚽ 𝄞"), "Müller ⚽ 𝄞");
  EXPECT_EQ(valid_utf8("a\xFF" "b"), "a\\xFFb");
  EXPECT_EQ(valid_utf8("\xC3"), "\\xC3");                   // cut sequence
  EXPECT_EQ(valid_utf8("\xC0\xAF"), "\\xC0\\xAF");          // overlong
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  EXPECT_NO_THROW((void)nlohmann::json(valid_utf8(all)).dump());
}

TEST(Utf8, BoundedCopyEndsBetweenCharacters) {
  char dst[6];
  set_wire_str(dst, "abcdü");  // ü is 2 bytes: 6 in all, 5 fit
  EXPECT_STREQ(dst, "abcd");
  set_wire_str(dst, "\xFF");
  EXPECT_STREQ(dst, "\\xFF");
  EXPECT_EQ(utf8_prefix("⚽⚽", 4), 3u);
}

TEST(ProtobufLog, MissingRequiredFieldsAreCountedNotPrinted) {
  route_protobuf_log("test");
  const auto before = bad_input_total();
  tiki::ssl::Referee r;  // every required field missing
  testing::internal::CaptureStderr();
  EXPECT_FALSE(r.ParseFromString(""));
  EXPECT_FALSE(r.ParseFromString(""));
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(bad_input_total(), before + 2);
  EXPECT_EQ(err.find("libprotobuf"), std::string::npos) << err;
}
