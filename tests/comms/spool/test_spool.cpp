#include <gtest/gtest.h>

#include <fstream>

#include "sample_reports.hpp"
#include "sfc/idl/byte_encoding.hpp"
#include "sfc/spool/crc32.hpp"
#include "sfc/spool/spool.hpp"
#include "temp_directory.hpp"

using namespace sfc;

namespace {

std::vector<std::uint8_t> payload(std::uint64_t seq, std::size_t size = 100) {
  std::vector<std::uint8_t> p(size);
  for (std::size_t i = 0; i < size; ++i) p[i] = static_cast<std::uint8_t>(seq * 7 + i);
  return p;
}

std::filesystem::path record_file(const std::filesystem::path& dir, std::uint64_t seq) {
  char name[32];
  std::snprintf(name, sizeof name, "%020llu.rec", static_cast<unsigned long long>(seq));
  return dir / name;
}

}  // namespace

TEST(SpoolCrc32, MatchesTheStandardCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(spool::crc32(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())), 0xCBF43926U);
}

TEST(Spool, AppendReadAcknowledgeInOrder) {
  test::TempDirectory dir("sfc-spool-basic");
  spool::Spool s({.directory = dir.path()});
  EXPECT_EQ(s.next_sequence(), 1U);
  for (std::uint64_t i = 1; i <= 4; ++i) EXPECT_EQ(s.append(payload(i)), i);
  EXPECT_EQ(s.pending(), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(s.read(3), payload(3));
  EXPECT_TRUE(s.acknowledge(2));
  EXPECT_FALSE(s.acknowledge(2));
  EXPECT_EQ(s.pending(), (std::vector<std::uint64_t>{1, 3, 4}));
  EXPECT_THROW(s.read(2), spool::SpoolError);
  EXPECT_EQ(s.size(), 3U);
  EXPECT_EQ(s.bytes(), 3U * (24U + 100U));
}

TEST(Spool, RestartKeepsRecordsAndNeverReusesASequenceNumber) {
  test::TempDirectory dir("sfc-spool-restart");
  {
    spool::Spool s({.directory = dir.path()});
    for (std::uint64_t i = 1; i <= 5; ++i) s.append(payload(i));
    s.acknowledge(5);   // the newest: only the high-water mark remembers it
    s.acknowledge(1);
  }
  spool::Spool s({.directory = dir.path()});
  EXPECT_EQ(s.pending(), (std::vector<std::uint64_t>{2, 3, 4}));
  EXPECT_EQ(s.next_sequence(), 6U);
  EXPECT_EQ(s.read(4), payload(4));
  EXPECT_EQ(s.recovery().records_kept, 3U);
  EXPECT_EQ(s.recovery().corrupt_records_removed, 0U);
}

// Found by fuzzing (tests/fuzz/regressions/spool): a 20-digit name past 2^64 - 1 made opening the
// spool throw std::out_of_range from stoull; it is no record of ours and is left alone.
TEST(Spool, ANameBeyondSixtyFourBitsIsNotARecord) {
  test::TempDirectory dir("sfc-spool-bigname");
  {
    spool::Spool s({.directory = dir.path()});
    s.append(payload(1));
  }
  std::ofstream(dir.path() / "99999999999999999999.rec") << "not a record";
  spool::Spool s({.directory = dir.path()});
  EXPECT_EQ(s.pending(), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(s.next_sequence(), 2U);
  EXPECT_EQ(s.recovery().corrupt_records_removed, 0U);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "99999999999999999999.rec"));
}

TEST(Spool, TornTailRecordIsDetectedAndDroppedEarlierRecordsKept) {
  test::TempDirectory dir("sfc-spool-torn");
  {
    spool::Spool s({.directory = dir.path()});
    for (std::uint64_t i = 1; i <= 3; ++i) s.append(payload(i, 1000));
  }
  // What a file system without ordered writes can leave after power loss: a short newest record,
  // and an interrupted temporary file.
  std::filesystem::resize_file(record_file(dir.path(), 3), 500);
  std::ofstream(dir.path() / "00000000000000000004.rec.tmp") << "half a record";
  spool::Spool s({.directory = dir.path()});
  EXPECT_EQ(s.pending(), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(s.read(2), payload(2, 1000));
  EXPECT_EQ(s.recovery().corrupt_records_removed, 1U);
  EXPECT_EQ(s.recovery().temporary_files_removed, 1U);
  ASSERT_EQ(s.recovery().messages.size(), 2U);
  const std::string all = s.recovery().messages[0] + "\n" + s.recovery().messages[1];
  EXPECT_NE(all.find("00000000000000000003.rec': payload is 476 bytes, header says 1000"), std::string::npos) << all;
  EXPECT_EQ(s.next_sequence(), 4U) << "the torn record's number must not be reused";
  EXPECT_FALSE(std::filesystem::exists(record_file(dir.path(), 3)));
}

TEST(Spool, FlippedByteFailsTheChecksum) {
  test::TempDirectory dir("sfc-spool-flip");
  {
    spool::Spool s({.directory = dir.path()});
    s.append(payload(1));
    s.append(payload(2));
  }
  {
    std::fstream f(record_file(dir.path(), 1), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(60);
    f.put('\x5a');
  }
  spool::Spool s({.directory = dir.path()});
  EXPECT_EQ(s.pending(), (std::vector<std::uint64_t>{2}));
  ASSERT_EQ(s.recovery().messages.size(), 1U);
  EXPECT_NE(s.recovery().messages[0].find("checksum mismatch"), std::string::npos);
}

TEST(Spool, BoundedByRecordsAndBytesDroppingTheOldest) {
  test::TempDirectory dir("sfc-spool-bounds");
  spool::Spool by_count({.directory = dir.path() / "count", .max_records = 3});
  for (std::uint64_t i = 1; i <= 5; ++i) by_count.append(payload(i));
  EXPECT_EQ(by_count.pending(), (std::vector<std::uint64_t>{3, 4, 5}));
  EXPECT_EQ(by_count.evicted(), 2U);

  spool::Spool by_bytes({.directory = dir.path() / "bytes", .max_bytes = 2 * 124 + 10});
  for (std::uint64_t i = 1; i <= 4; ++i) by_bytes.append(payload(i));
  EXPECT_EQ(by_bytes.pending(), (std::vector<std::uint64_t>{3, 4}));
  EXPECT_LE(by_bytes.bytes(), 2U * 124U + 10U);
  EXPECT_THROW(by_bytes.append(payload(9, 1000)), spool::SpoolError);
}

TEST(Spool, ClearErrors) {
  test::TempDirectory dir("sfc-spool-errors");
  spool::Spool s({.directory = dir.path()});
  try {
    spool::Spool second({.directory = dir.path()});
    FAIL();
  } catch (const spool::SpoolError& e) {
    EXPECT_NE(std::string(e.what()).find("is in use by another spool"), std::string::npos);
  }
  s.append(10, payload(10));
  try {
    s.append(7, payload(7));
    FAIL();
  } catch (const spool::SpoolError& e) {
    EXPECT_NE(std::string(e.what()).find("append sequence = 7. Violated constraint: sequence >= next_sequence() = 11"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((spool::Spool({.directory = dir.path() / "x", .max_records = 0})), spool::SpoolError);
  EXPECT_THROW((spool::Spool({.directory = ""})), spool::SpoolError);
}

TEST(Spool, ReportsReplayInSequenceOrderAfterRestart) {
  test::TempDirectory dir("sfc-spool-reports");
  {
    spool::Spool s({.directory = dir.path()});
    for (int i = 0; i < 6; ++i) {
      auto report = test::sample_report(s.next_sequence());
      s.append(report.sequence_number, idl::encode(report));
    }
    s.acknowledge(1);
    s.acknowledge(4);
  }
  spool::Spool s({.directory = dir.path()});
  std::vector<std::uint64_t> replayed;
  for (std::uint64_t seq : s.pending()) {
    const auto report = idl::decode<idl::SuperquadricReport>(s.read(seq));
    EXPECT_EQ(report, test::sample_report(seq));
    replayed.push_back(report.sequence_number);
  }
  EXPECT_EQ(replayed, (std::vector<std::uint64_t>{2, 3, 5, 6}));
}
