// A million mutated SSL-Vision packets through the decoder, built with AddressSanitizer and
// UndefinedBehaviorSanitizer: no crash, no sanitizer report, every frame that comes out is sane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

#include "tiki/common/seq.hpp"
#include "tiki/vision/decoder.hpp"

using namespace tiki;

namespace {

std::vector<std::uint8_t> fixture(const char* name) {
  std::ifstream f(std::string(TIKI_FIXTURES_DIR) + "/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

// One mutation of a seed packet, the kinds a coverage-guided fuzzer tries first.
std::vector<std::uint8_t> mutate(std::vector<std::uint8_t> m, const std::vector<std::uint8_t>& other,
                                 std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return n == 0 ? 0 : rng() % n; };
  switch (rng() % 7) {
    case 0:  // flip bits
      for (int k = 0, n = 1 + static_cast<int>(rng() % 8); k < n && !m.empty(); ++k) {
        m[pick(m.size())] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      }
      break;
    case 1:  // interesting bytes (varint and length edges)
      for (int k = 0; k < 3 && !m.empty(); ++k) {
        static const std::uint8_t v[] = {0x00, 0x01, 0x7f, 0x80, 0xff, 0x0a, 0x12, 0x1a};
        m[pick(m.size())] = v[rng() % sizeof v];
      }
      break;
    case 2:  // truncate
      m.resize(pick(m.size() + 1));
      break;
    case 3: {  // insert random bytes
      const std::size_t at = pick(m.size() + 1);
      std::vector<std::uint8_t> add(1 + rng() % 16);
      for (auto& b : add) b = static_cast<std::uint8_t>(rng());
      m.insert(m.begin() + static_cast<std::ptrdiff_t>(at), add.begin(), add.end());
      break;
    }
    case 4: {  // duplicate a chunk
      if (m.size() < 2) break;
      const std::size_t a = pick(m.size()), len = 1 + pick(std::min<std::size_t>(64, m.size() - a));
      std::vector<std::uint8_t> chunk(m.begin() + static_cast<std::ptrdiff_t>(a),
                                      m.begin() + static_cast<std::ptrdiff_t>(a + len));
      m.insert(m.begin() + static_cast<std::ptrdiff_t>(pick(m.size())), chunk.begin(), chunk.end());
      break;
    }
    case 5: {  // splice with the other packet
      const std::size_t a = pick(m.size() + 1), b = pick(other.size() + 1);
      m.resize(a);
      m.insert(m.end(), other.begin() + static_cast<std::ptrdiff_t>(b), other.end());
      break;
    }
    default:  // overwrite a 4-byte float or an 8-byte double with extremes (NaN, inf, huge)
      if (m.size() >= 8) {
        const std::uint64_t v[] = {0x7ff8000000000000ULL, 0x7ff0000000000000ULL, 0xfff0000000000000ULL,
                                   0x7fc000007fc00000ULL, 0x4f8000004f800000ULL, 0};
        const std::uint64_t x = v[rng() % 6];
        std::memcpy(&m[pick(m.size() - 7)], &x, rng() % 2 ? 4 : 8);
      }
      break;
  }
  return m;
}

}  // namespace

TEST(VisionFuzz, AMillionMutatedPacketsDecodeSafely) {
  BadInput bad("fuzz");
  vision::Decoder d(bad);
  const auto geometry = fixture("grsim_geometry.bin"), detection = fixture("grsim_detection.bin");
  ASSERT_FALSE(geometry.empty());
  std::mt19937 rng(1234567);
  std::uint64_t frames = 0, geometries = 0;
  std::vector<std::uint8_t> current = geometry;
  for (int i = 0; i < 1'000'000; ++i) {
    // Mostly fresh mutations of a seed, sometimes stacked on the last mutant.
    if (i % 4 != 0) current = (i % 2 == 0) ? geometry : detection;
    current = mutate(current, (i % 3 == 0) ? detection : geometry, rng);
    if (current.size() > 4096) current.resize(4096);
    auto out = d.decode(current, 100.0 + i * 1e-3, "fuzz");
    if (out.geometry) {
      geometries++;
      ASSERT_TRUE(std::isfinite((*out.geometry)->field_length));
    }
    if (out.frame) {
      frames++;
      for (const auto& r : view((*out.frame)->robots_blue)) {
        ASSERT_TRUE(std::isfinite(r.pos.x) && std::abs(r.pos.x) <= 20 && r.id < 16);
      }
      for (const auto& b : view((*out.frame)->balls)) {
        ASSERT_TRUE(std::isfinite(b.pos.y) && std::abs(b.pos.y) <= 20);
      }
      ASSERT_TRUE(std::isfinite((*out.frame)->t_capture));
    }
  }
  RecordProperty("frames", static_cast<int>(frames));
  RecordProperty("geometries", static_cast<int>(geometries));
  EXPECT_GT(frames, 1000u);         // the mutants still reach the conversion code
  EXPECT_GT(bad.total(), 100000u);  // and most are refused, counted
}
