// The scanner framing protocol without USB: CRC-32 against its published check value, and the
// streaming parser against streams with known damage, fed in every chunking.
#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <string_view>

#include "sfc/usb/crc32.hpp"
#include "sfc/usb/framing_parser.hpp"
#include "sfc/usb/profile_frame.hpp"

namespace {

using sfc::usb::FramingParser;
using sfc::usb::ProfileFrame;
using sfc::usb::ProfileHeader;

std::span<const uint8_t> bytes(std::string_view s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

// Profile `seq` with `columns` columns whose values encode (seq, column): checkable after parsing.
std::vector<uint16_t> profile_values(uint32_t seq, uint16_t columns) {
  std::vector<uint16_t> v(columns);
  for (uint16_t c = 0; c < columns; ++c) v[c] = static_cast<uint16_t>((seq * 7 + c) % 256);
  return v;
}

void append_frame(std::vector<uint8_t>& wire, uint32_t seq, uint16_t columns = 64, uint8_t flags = 0) {
  ProfileHeader h;
  h.sequence = seq;
  h.timestamp_ns = 1'000'000ull * seq;
  h.flags = flags;
  h.bins = 256;
  sfc::usb::encode_profile_frame(h, profile_values(seq, columns), wire);
}

struct Collected {
  std::vector<uint32_t> sequences;
  bool values_ok = true;
};

FramingParser collecting(Collected& out) {
  return FramingParser([&out](const ProfileFrame& f) {
    out.sequences.push_back(f.header.sequence);
    auto expected = profile_values(f.header.sequence, f.header.columns);
    for (uint16_t c = 0; c < f.header.columns; ++c)
      if (f.range(c) != expected[c]) out.values_ok = false;
  });
}

void feed_in_chunks(FramingParser& p, const std::vector<uint8_t>& wire, size_t chunk) {
  for (size_t i = 0; i < wire.size(); i += chunk)
    p.feed({wire.data() + i, std::min(chunk, wire.size() - i)});
}

TEST(UsbFraming, Crc32MatchesTheStandardCheckValue) {
  EXPECT_EQ(sfc::usb::crc32(bytes("123456789")), 0xCBF43926u);
  EXPECT_EQ(sfc::usb::crc32(bytes("")), 0u);
  EXPECT_EQ(sfc::usb::crc32(bytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(UsbFraming, Crc32InPiecesEqualsCrc32Whole) {
  std::vector<uint8_t> data(1000);
  std::iota(data.begin(), data.end(), 0);
  const uint32_t whole = sfc::usb::crc32(data);
  for (size_t cut : {0u, 1u, 15u, 16u, 17u, 500u, 999u, 1000u}) {
    std::span<const uint8_t> all(data);
    EXPECT_EQ(sfc::usb::crc32(all.subspan(cut), sfc::usb::crc32(all.first(cut))), whole) << "cut at " << cut;
  }
}

TEST(UsbFraming, EncodedFrameHasTheDocumentedLayout) {
  std::vector<uint8_t> wire;
  ProfileHeader h;
  h.flags = sfc::usb::profile_flag_scan_start;
  h.sequence = 0x01020304;
  h.timestamp_ns = 0x1122334455667788ull;
  h.bins = 256;
  h.no_measurement = 0xFFFF;
  const uint16_t range[2] = {0x0102, 0x00FF};
  sfc::usb::encode_profile_frame(h, range, wire);
  ASSERT_EQ(wire.size(), 36u);
  EXPECT_EQ(std::string(wire.begin(), wire.begin() + 4), "SFCP");
  EXPECT_EQ(wire[4], 1);
  EXPECT_EQ(wire[5], 1);
  EXPECT_EQ(wire[6], 2);  // columns, little-endian
  EXPECT_EQ(wire[7], 0);
  EXPECT_EQ(wire[8], 0x04);
  EXPECT_EQ(wire[11], 0x01);
  EXPECT_EQ(wire[12], 0x88);
  EXPECT_EQ(wire[19], 0x11);
  EXPECT_EQ(wire[20], 0x00);  // bins 256
  EXPECT_EQ(wire[21], 0x01);
  EXPECT_EQ(wire[24], 4);  // payload bytes
  EXPECT_EQ(wire[28], 0x02);
  EXPECT_EQ(wire[29], 0x01);
  const uint32_t crc = sfc::usb::crc32({wire.data(), 32});
  EXPECT_EQ(wire[32] | wire[33] << 8 | wire[34] << 16 | uint32_t{wire[35]} << 24, crc);
}

TEST(UsbFraming, CleanStreamParsesCompletelyInEveryChunking) {
  std::vector<uint8_t> wire;
  for (uint32_t s = 0; s < 50; ++s) append_frame(wire, s, static_cast<uint16_t>(1 + s * 13 % 700));
  for (size_t chunk : {1u, 2u, 3u, 7u, 31u, 32u, 33u, 512u, 4096u, 1u << 20}) {
    Collected got;
    auto parser = collecting(got);
    feed_in_chunks(parser, wire, chunk);
    EXPECT_EQ(got.sequences.size(), 50u) << "chunk " << chunk;
    EXPECT_TRUE(got.values_ok);
    EXPECT_EQ(parser.stats().bytes_skipped, 0u);
    EXPECT_EQ(parser.stats().frames_missing, 0u);
    EXPECT_EQ(parser.buffered_bytes(), 0u);
    EXPECT_EQ(parser.stats().bytes_in, wire.size());
  }
}

TEST(UsbFraming, CorruptCrcLosesOnlyThatFrame) {
  std::vector<uint8_t> wire;
  size_t corrupt_at = 0;
  for (uint32_t s = 0; s < 10; ++s) {
    if (s == 4) corrupt_at = wire.size() + 40;  // a payload byte of frame 4
    append_frame(wire, s);
  }
  wire[corrupt_at] ^= 0x10;
  for (size_t chunk : {1u, 100u, 100000u}) {
    Collected got;
    auto parser = collecting(got);
    feed_in_chunks(parser, wire, chunk);
    EXPECT_EQ(got.sequences, (std::vector<uint32_t>{0, 1, 2, 3, 5, 6, 7, 8, 9}));
    EXPECT_EQ(parser.stats().bad_crc, 1u);
    EXPECT_EQ(parser.stats().truncated, 0u);
    EXPECT_EQ(parser.stats().sequence_gaps, 1u);
    EXPECT_EQ(parser.stats().frames_missing, 1u);
    EXPECT_EQ(parser.stats().bytes_skipped, sfc::usb::profile_frame_bytes(64));
  }
}

TEST(UsbFraming, TruncatedFrameIsCountedAndTheNextOneParses) {
  std::vector<uint8_t> wire, cut;
  append_frame(wire, 0);
  append_frame(cut, 1);
  wire.insert(wire.end(), cut.begin(), cut.begin() + 50);  // frame 1 cut short mid-payload
  append_frame(wire, 2);
  append_frame(wire, 3);
  for (size_t chunk : {1u, 64u, 100000u}) {
    Collected got;
    auto parser = collecting(got);
    feed_in_chunks(parser, wire, chunk);
    EXPECT_EQ(got.sequences, (std::vector<uint32_t>{0, 2, 3}));
    EXPECT_EQ(parser.stats().truncated, 1u);
    EXPECT_EQ(parser.stats().bad_crc, 0u);
    EXPECT_EQ(parser.stats().bytes_skipped, 50u);
  }
}

TEST(UsbFraming, FrameCutByTheEndOfTheStreamCountsAtFinish) {
  std::vector<uint8_t> wire;
  append_frame(wire, 0);
  append_frame(wire, 1);
  wire.resize(wire.size() - 10);
  Collected got;
  auto parser = collecting(got);
  parser.feed(wire);
  EXPECT_EQ(got.sequences.size(), 1u);
  EXPECT_GT(parser.buffered_bytes(), 0u);
  parser.finish();
  EXPECT_EQ(parser.stats().truncated, 1u);
  EXPECT_EQ(parser.buffered_bytes(), 0u);
}

TEST(UsbFraming, CorruptLengthFieldDoesNotSwallowTheFollowingFrames) {
  std::vector<uint8_t> wire;
  append_frame(wire, 0, 8);
  const size_t second = wire.size();
  for (uint32_t s = 1; s < 6; ++s) append_frame(wire, s, 8);
  // Frame 1 now claims 4000 columns: a parser trusting it would wait for 8 KB and eat frames 2..5.
  wire[second + 6] = 0xA0;
  wire[second + 7] = 0x0F;
  wire[second + 24] = 0x40;
  wire[second + 25] = 0x1F;
  Collected got;
  auto parser = collecting(got);
  parser.feed(wire);
  EXPECT_EQ(got.sequences, (std::vector<uint32_t>{0, 2, 3, 4, 5}))
      << "the frames after the damaged one are delivered without waiting for more input";
  EXPECT_EQ(parser.stats().truncated, 1u) << "a valid frame inside its claimed length cut it short";
  EXPECT_EQ(parser.buffered_bytes(), 0u) << "nothing waits: the later frames resolved it";
}

TEST(UsbFraming, ImpossibleHeadersAreSkipped) {
  std::vector<uint8_t> wire;
  append_frame(wire, 0, 8);
  const size_t second = wire.size();
  append_frame(wire, 1, 8);
  append_frame(wire, 2, 8);
  wire[second + 4] = 9;  // version 9
  Collected got;
  auto parser = collecting(got);
  parser.feed(wire);
  EXPECT_EQ(got.sequences, (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(parser.stats().bad_header, 1u);
}

TEST(UsbFraming, GarbageAndFalseMagicsBetweenFramesAreSkipped) {
  std::vector<uint8_t> wire;
  std::mt19937 rng(3);
  size_t garbage = 0;
  for (uint32_t s = 0; s < 200; ++s) {
    append_frame(wire, s, 32);
    const size_t n = rng() % 40;
    for (size_t i = 0; i < n; ++i) wire.push_back(static_cast<uint8_t>(rng()));
    const char* fake = "SFCSFCPSF";  // magic prefixes and a magic with a nonsense header
    wire.insert(wire.end(), fake, fake + 9);
    garbage += n + 9;
  }
  for (size_t chunk : {1u, 13u, 1000u}) {
    Collected got;
    auto parser = collecting(got);
    feed_in_chunks(parser, wire, chunk);
    parser.finish();
    EXPECT_EQ(got.sequences.size(), 200u) << "chunk " << chunk;
    EXPECT_TRUE(got.values_ok);
    EXPECT_EQ(parser.stats().bytes_skipped, garbage);
    EXPECT_EQ(parser.stats().frames_missing, 0u);
  }
}

TEST(UsbFraming, SequenceGapsWrapAndRestartsAreTold) {
  std::vector<uint8_t> wire;
  for (uint32_t s : {10u, 11u, 15u, 16u, 3u, 4u}) append_frame(wire, s, 4);
  for (uint32_t s : {0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u}) append_frame(wire, s, 4);
  Collected got;
  auto parser = collecting(got);
  parser.feed(wire);
  EXPECT_EQ(got.sequences.size(), 10u);
  EXPECT_EQ(parser.stats().sequence_gaps, 1u);      // 11 -> 15; 0xFFFFFFFF -> 0 is no gap
  EXPECT_EQ(parser.stats().frames_missing, 3u);
  EXPECT_EQ(parser.stats().sequence_restarts, 2u);  // 16 -> 3, and 4 -> 0xFFFFFFFE (backwards mod 2^32)
}

TEST(UsbFraming, RestartSequenceForgetsTheLastNumber) {
  std::vector<uint8_t> a, b;
  append_frame(a, 100, 4);
  append_frame(b, 0, 4);
  Collected got;
  auto parser = collecting(got);
  parser.feed(a);
  parser.restart_sequence();
  parser.feed(b);
  EXPECT_EQ(parser.stats().sequence_restarts + parser.stats().sequence_gaps, 0u);
}

TEST(UsbFraming, RandomDamageNeverCrashesAndCleanFramesSurvive) {
  std::mt19937 rng(11);
  for (int round = 0; round < 20; ++round) {
    std::vector<uint8_t> wire;
    std::vector<bool> damaged;
    for (uint32_t s = 0; s < 100; ++s) {
      const size_t start = wire.size();
      append_frame(wire, s, static_cast<uint16_t>(1 + rng() % 300));
      const bool hit = rng() % 4 == 0;
      if (hit) wire[start + rng() % (wire.size() - start)] ^= static_cast<uint8_t>(1 + rng() % 255);
      damaged.push_back(hit);
    }
    Collected got;
    auto parser = collecting(got);
    feed_in_chunks(parser, wire, 1 + rng() % 3000);
    parser.finish();
    EXPECT_TRUE(got.values_ok);
    for (uint32_t s = 0; s < 100; ++s) {
      if (damaged[s]) continue;
      EXPECT_NE(std::find(got.sequences.begin(), got.sequences.end(), s), got.sequences.end())
          << "undamaged frame " << s << " lost in round " << round;
    }
  }
}

}  // namespace
