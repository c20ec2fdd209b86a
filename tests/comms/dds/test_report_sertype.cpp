// The report topic's own sertype (comms/dds/src/report_sertype.cpp) against Cyclone's idlc
// serializer as ground truth: the same bytes and key hash for the same report, decoding of what
// idlc writes in every encoding a foreign writer may use, a clear error for every truncation and
// forgery, and matching with idlc-typed endpoints in this and in another process.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata_default.h>

#include "dds_test_environment.hpp"
#include "large_reports.hpp"
#include "peer_publisher_process.hpp"
#include "report_sertype.hpp"
#include "sample_reports.hpp"
#include "sfc/dds/endpoint.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;
using Bytes = std::vector<unsigned char>;

namespace {

// Cyclone's own sertype for the idlc type, taken from a sample it delivered (there is no public
// call that returns a topic's sertype), and ours, unregistered (serdata ops need no domain).
class SertypeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    idlc_topic_ = dds::check(dds_create_topic(participant_.handle(), idl::TopicTraits<Report>::descriptor(),
                                              "SertypeTestIdlc", nullptr, nullptr),
                             "dds_create_topic", "idlc");
    const dds_entity_t writer = dds::check(dds_create_writer(participant_.handle(), idlc_topic_, nullptr, nullptr),
                                           "dds_create_writer", "idlc");
    const dds_entity_t reader = dds::check(dds_create_reader(participant_.handle(), idlc_topic_, nullptr, nullptr),
                                           "dds_create_reader", "idlc");
    const Report probe = test::sample_report(1);
    const idl::WireSample<Report> wire(probe);
    dds::check(dds_write(writer, wire.get()), "dds_write", "idlc");
    ddsi_serdata* taken = nullptr;
    dds_sample_info_t info;
    for (int i = 0; i < 500 && dds_takecdr(reader, &taken, 1, &info, 0) <= 0; ++i) dds_sleepfor(DDS_MSECS(10));
    ASSERT_NE(taken, nullptr);
    idlc_ = taken->type;   // kept alive by the topic
    ddsi_serdata_unref(taken);
    ours_ = dds::detail::new_report_sertype();
  }
  void TearDown() override {
    if (ours_ != nullptr) dds::detail::delete_report_sertype(ours_);
  }

  static Bytes bytes_of(ddsi_serdata* d) {
    Bytes b(ddsi_serdata_size(d));
    ddsi_serdata_to_ser(d, 0, b.size(), b.data());
    return b;
  }
  // What Cyclone's idlc path puts on the wire for the C struct `wire`.
  Bytes idlc_bytes(const sfc_report_SuperquadricReport& wire) const {
    ddsi_serdata* d = ddsi_serdata_from_sample(idlc_, SDK_DATA, &wire);
    EXPECT_NE(d, nullptr);
    Bytes b = bytes_of(d);
    ddsi_serdata_unref(d);
    return b;
  }
  Bytes idlc_bytes(const Report& r) const {
    const idl::WireSample<Report> wire(r);
    return idlc_bytes(*wire.get());
  }
  Bytes our_bytes(const Report& r) const {
    ddsi_serdata* d = ddsi_serdata_from_sample(ours_, SDK_DATA, &r);
    EXPECT_NE(d, nullptr);
    Bytes b = bytes_of(d);
    ddsi_serdata_unref(d);
    return b;
  }
  // The idlc serializer's output in another byte order / XCDR version, with its header.
  Bytes idlc_stream_bytes(const Report& r, bool big_endian, std::uint32_t xcdr_version) const {
    const idl::WireSample<Report> wire(r);
    const auto* type = reinterpret_cast<const ddsi_sertype_default*>(idlc_);
    Bytes body;
    if (big_endian) {
      dds_ostreamBE_t os;
      dds_ostreamBE_init(&os, 0, xcdr_version);
      EXPECT_TRUE(dds_stream_write_sampleBE(&os, wire.get(), type));
      body.assign(os.x.m_buffer, os.x.m_buffer + os.x.m_index);
      dds_ostreamBE_fini(&os);
    } else {
      dds_ostream_t os;
      dds_ostream_init(&os, 0, xcdr_version);
      EXPECT_TRUE(dds_stream_write_sample(&os, wire.get(), type));
      body.assign(os.m_buffer, os.m_buffer + os.m_index);
      dds_ostream_fini(&os);
    }
    const unsigned char id = xcdr_version == 2 ? (big_endian ? 0x06 : 0x07) : (big_endian ? 0x00 : 0x01);
    const std::size_t pad = (4 - body.size() % 4) % 4;
    Bytes b(4 + body.size() + pad, 0);   // header, body, zero padding
    b[1] = id;
    b[3] = static_cast<unsigned char>(pad);
    std::copy(body.begin(), body.end(), b.begin() + 4);
    return b;
  }
  ddsi_serdata* our_serdata(const Bytes& b, std::size_t size) const {
    return dds::detail::report_serdata_from_bytes(ours_, SDK_DATA, b.data(), size);
  }

  dds::Participant participant_{test::loopback_participant()};
  dds_entity_t idlc_topic_ = 0;
  const ddsi_sertype* idlc_ = nullptr;
  ddsi_sertype* ours_ = nullptr;
};

// Reports that exercise every alignment and size the layout has.
std::vector<Report> varied_reports() {
  std::vector<Report> v;
  v.push_back(test::sample_report(1));
  Report empty = test::sample_report(2, 0, "b");   // empty strings and sequences
  empty.pass.vehicle_id.clear();
  empty.pass.pass_id.clear();
  empty.unexplained_point_count = 0;
  empty.unexplained_points_draco.clear();
  v.push_back(empty);
  Report blank;   // every field at its default, brick_id empty
  v.push_back(blank);
  for (std::size_t n = 1; n <= 8; ++n) {   // string and octet lengths around each padding case
    Report r = test::sample_report(10 + n, static_cast<std::uint32_t>(n % 3), std::string(n, 'k'));
    r.pass.vehicle_id = std::string(n + 1, 'v');
    r.pass.pass_id = std::string(2 * n, 'p');
    r.unexplained_points_draco.assign(n, static_cast<std::uint8_t>(n));
    v.push_back(r);
  }
  Report fresh = test::sample_report(20, 2);   // the new fields at their defaults
  for (auto& p : fresh.parts) p = {p.label, p.codes, p.residual, p.point_count};
  fresh.inspection = {};
  v.push_back(fresh);
  Report extremes = test::sample_report(21, 3);   // every bit of the new fields used
  extremes.inspection.inspection_id = UINT64_MAX;
  extremes.inspection.pass_count = UINT32_MAX;
  extremes.inspection.final_model = false;
  extremes.parts[1].prior_mask = 0x7FFF;
  extremes.parts[2].seen_fraction = 1.0F;
  extremes.parts[2].area_m2 = 3.4e38F;
  v.push_back(extremes);
  Report big = test::sample_report(99, 500, std::string(300, 'x'));   // large: parts, strings, Draco
  big.unexplained_points_draco.resize(200'000);
  for (std::size_t i = 0; i < big.unexplained_points_draco.size(); ++i)
    big.unexplained_points_draco[i] = static_cast<std::uint8_t>(i * 7);
  big.sequence_number = UINT64_MAX;
  big.time_ns = INT64_MIN;
  v.push_back(big);
  return v;
}

std::string decode_error(const Bytes& b, std::size_t size) {
  Report r;
  try {
    dds::detail::decode_report(b.data(), size, r);
  } catch (const idl::MalformedSample& e) {
    return e.what();
  }
  return "";
}

void put_u32(Bytes& b, std::size_t offset, std::uint32_t v) { std::memcpy(b.data() + offset, &v, 4); }

}  // namespace

TEST_F(SertypeTest, WritesTheIdlcBytesForEveryReport) {
  for (const Report& r : varied_reports()) {
    const Bytes ours = our_bytes(r);
    const Bytes idlc = idlc_bytes(r);
    ASSERT_EQ(ours.size(), idlc.size()) << "brick '" << r.brick_id.substr(0, 20) << "' #" << r.sequence_number;
    EXPECT_EQ(ours, idlc) << "brick '" << r.brick_id.substr(0, 20) << "' #" << r.sequence_number;
    EXPECT_EQ(ours.size(), dds::detail::encoded_report_size(r));
    EXPECT_EQ(ours.size() % 4, 0U);
  }
}

TEST_F(SertypeTest, AStringWithAnEmbeddedNulIsCutThereAsTheCStringPathDid) {
  Report r = test::sample_report(3);
  r.pass.pass_id = std::string("ab\0cd", 5);
  Report cut = r;
  cut.pass.pass_id = "ab";
  EXPECT_EQ(our_bytes(r), idlc_bytes(cut));
}

TEST_F(SertypeTest, ForgedPartCountIsWrittenAsTheWireStructSaysAndReadBackAsAnError) {
  const Report r = test::sample_report(4, 2);
  const idl::WireSample<Report> wire(r);
  sfc_report_SuperquadricReport bad = *wire.get();
  bad.part_count = 5;
  const Bytes idlc = idlc_bytes(bad);
  Bytes ours(dds::detail::encoded_report_size(r));
  dds::detail::encode_report(r, 5, ours.data());
  EXPECT_EQ(ours, idlc);
  EXPECT_NE(decode_error(ours, ours.size()).find("'ranger3d-01' #4: part_count = 5 but the sample carries 2 parts. "
                                                 "Violated constraint: part_count == length(parts)"),
            std::string::npos)
      << decode_error(ours, ours.size());
}

TEST_F(SertypeTest, KeyHashIsCyclonesForTheIdlcType) {
  // Serialized key lengths (4 + characters + NUL) 5 to 104: both sides of Cyclone's 16-byte limit.
  for (const std::string& id : {std::string("ranger3d-01"), std::string(), std::string("a"), std::string(10, 'b'),
                                std::string(11, 'c'), std::string(12, 'd'), std::string(15, 'e'),
                                std::string(100, 'z')}) {
    const Report r = test::sample_report(1, 1, id);
    const idl::WireSample<Report> wire(r);
    ddsi_serdata* idlc = ddsi_serdata_from_sample(idlc_, SDK_DATA, wire.get());
    ddsi_serdata* ours = ddsi_serdata_from_sample(ours_, SDK_DATA, &r);
    for (const bool force_md5 : {false, true}) {
      ddsi_keyhash_t a{}, b{};
      ddsi_serdata_get_keyhash(idlc, &a, force_md5);
      ddsi_serdata_get_keyhash(ours, &b, force_md5);
      EXPECT_EQ(0, std::memcmp(a.value, b.value, 16)) << "brick_id '" << id << "' force_md5 " << force_md5;
    }
    // The same key from received bytes (here: big-endian ones) hashes the same.
    const Bytes be = idlc_stream_bytes(r, true, 1);
    ddsi_serdata* received = our_serdata(be, be.size());
    ddsi_keyhash_t a{}, c{};
    ddsi_serdata_get_keyhash(idlc, &a, false);
    ddsi_serdata_get_keyhash(received, &c, false);
    EXPECT_EQ(0, std::memcmp(a.value, c.value, 16)) << "brick_id '" << id << "' from big-endian bytes";
    EXPECT_TRUE(ddsi_serdata_eqkey(ours, received));
    EXPECT_EQ(ours->hash, received->hash);
    ddsi_serdata_unref(received);
    ddsi_serdata_unref(idlc);
    ddsi_serdata_unref(ours);
  }
}

TEST_F(SertypeTest, InstancesAreToldApartByBrickIdOnly) {
  const Report a1 = test::sample_report(1, 2, "brick-a");
  const Report a2 = test::sample_report(2, 0, "brick-a");
  const Report b = test::sample_report(1, 2, "brick-b");
  ddsi_serdata* da1 = ddsi_serdata_from_sample(ours_, SDK_DATA, &a1);
  ddsi_serdata* da2 = ddsi_serdata_from_sample(ours_, SDK_DATA, &a2);
  ddsi_serdata* db = ddsi_serdata_from_sample(ours_, SDK_DATA, &b);
  ddsi_serdata* key = ddsi_serdata_from_sample(ours_, SDK_KEY, &a2);
  const Bytes idlc = idlc_bytes(a1);
  ddsi_serdata* idlc_default = ddsi_serdata_from_sample(idlc_, SDK_DATA, idl::WireSample<Report>(a1).get());
  EXPECT_TRUE(ddsi_serdata_eqkey(da1, da2));
  EXPECT_EQ(da1->hash, da2->hash);
  EXPECT_FALSE(ddsi_serdata_eqkey(da1, db));
  EXPECT_TRUE(ddsi_serdata_eqkey(da1, key));
  EXPECT_FALSE(ddsi_serdata_eqkey(da1, idlc_default));   // another serdata kind is never "equal"
  // The key-only form Cyclone keeps per instance keeps the key, and gives it back as a sample.
  ddsi_serdata* untyped = ddsi_serdata_to_untyped(da1);
  EXPECT_TRUE(ddsi_serdata_eqkey(untyped, key));
  EXPECT_EQ(untyped->hash, da1->hash);
  Report back = test::sample_report(7);
  ASSERT_TRUE(ddsi_serdata_untyped_to_sample(ours_, untyped, &back, nullptr, nullptr));
  EXPECT_EQ(back.brick_id, "brick-a");
  EXPECT_EQ(back.sequence_number, 0U);
  for (ddsi_serdata* d : {da1, da2, db, key, idlc_default, untyped}) ddsi_serdata_unref(d);
}

TEST_F(SertypeTest, DecodesIdlcBytesInBothByteOrdersAndBothXcdrVersions) {
  for (const Report& r : varied_reports()) {
    for (const bool big_endian : {false, true}) {
      for (const std::uint32_t xcdr : {1U, 2U}) {
        const Bytes b = idlc_stream_bytes(r, big_endian, xcdr);
        ddsi_serdata* d = our_serdata(b, b.size());
        ASSERT_NE(d, nullptr);
        Report back = test::sample_report(1234, 9, "stale");   // storage to be reused and overwritten
        if (r.brick_id.empty()) {
          EXPECT_THROW(dds::detail::read_report(*d, back), idl::MalformedSample);   // valid bytes, invalid report
          dds::detail::decode_report(b.data(), b.size(), back);
        } else {
          dds::detail::read_report(*d, back);
        }
        EXPECT_EQ(back, r) << "#" << r.sequence_number << (big_endian ? " big-endian" : " little-endian") << " XCDR"
                           << xcdr;
        ddsi_serdata_unref(d);
      }
    }
  }
}

TEST_F(SertypeTest, Xcdr2BytesDifferFromXcdr1ForThisType) {
  // Ground truth for the test above: XCDR2 aligns 8-byte values to 4 and puts a DHEADER before
  // the sequence of parts, so its bytes are not XCDR1's (or decoding both would prove little).
  for (const Report& r : varied_reports()) EXPECT_NE(idlc_stream_bytes(r, false, 1), idlc_stream_bytes(r, false, 2));
}

TEST_F(SertypeTest, EveryTruncationIsAnErrorNamingFieldAndOffset) {
  for (const Report& r : {test::sample_report(5, 3), test::sample_report(6, 0, "x")}) {
    for (const bool big_endian : {false, true}) {
      for (const std::uint32_t xcdr : {1U, 2U}) {
        const Bytes b = idlc_stream_bytes(r, big_endian, xcdr);
        for (std::size_t n = 0; n < b.size(); ++n) {
          const std::string error = decode_error(b, n);
          ASSERT_FALSE(error.empty()) << n << " of " << b.size() << " bytes decoded";
          EXPECT_NE(error.find("Violated constraint"), std::string::npos) << error;
          if (n >= 8) {
            EXPECT_NE(error.find(" at offset "), std::string::npos) << error;
          }
          // Through the serdata as Cyclone builds it from a message: kept, and an error on take.
          ddsi_serdata* d = our_serdata(b, n);
          ASSERT_NE(d, nullptr);
          Report into;
          EXPECT_FALSE(ddsi_serdata_to_sample(d, &into, nullptr, nullptr));
          EXPECT_THROW(dds::detail::read_report(*d, into), idl::MalformedSample);
          ddsi_serdata_unref(d);
        }
      }
    }
  }
  // The same with the padding count cleared, so that the truncation is not hidden by it.
  Bytes b = idlc_stream_bytes(test::sample_report(5, 3), false, 1);
  b[3] = 0;
  for (std::size_t n = 0; n + 4 <= b.size() - 4; ++n) EXPECT_FALSE(decode_error(b, n).empty()) << n;
}

TEST_F(SertypeTest, ForgedFieldsAreNamedWithTheirOffsetAndWhatWouldBeValid) {
  const Bytes good = idlc_bytes(test::sample_report(8, 2));
  {
    Bytes b = good;
    put_u32(b, 4, 0);   // brick_id's length
    EXPECT_NE(decode_error(b, b.size()).find("brick_id at offset 4: string length 0. Violated constraint: length >= 1"),
              std::string::npos)
        << decode_error(b, b.size());
  }
  {
    Bytes b = good;
    b[4 + 4 + 12 - 1] = 'X';   // "ranger3d-01" (12 bytes with its NUL) loses the NUL
    EXPECT_NE(decode_error(b, b.size()).find("brick_id at offset 8: no terminating NUL"), std::string::npos)
        << decode_error(b, b.size());
  }
  {
    Bytes b = good;
    put_u32(b, 4, 1'000'000);   // brick_id longer than the sample
    EXPECT_NE(decode_error(b, b.size()).find("brick_id at offset 8: needs 1000000 bytes"), std::string::npos)
        << decode_error(b, b.size());
  }
  {
    // length(parts) follows part_count (both 2 here): the first such pair after the header and
    // the strings (no earlier u32 field of this report holds 2), 4-aligned in the body.
    std::size_t parts_length_at = 0;
    for (std::size_t at = 8; at + 4 <= good.size() && parts_length_at == 0; at += 4) {
      std::uint32_t previous = 0, here = 0;
      std::memcpy(&previous, good.data() + at - 4, 4);
      std::memcpy(&here, good.data() + at, 4);
      if (previous == 2 && here == 2) parts_length_at = at;
    }
    // header 4, brick_id 16, 3 x u64 24, two strings (17 and 11 bytes, then 1 pad), pass index
    // and speed 8, the pose 56, the table 120, part_count 4
    ASSERT_EQ(parts_length_at, 4U + 16 + 24 + 17 + 3 + 11 + 1 + 8 + 56 + 120 + 4) << "layout assumption";
    Bytes b = good;
    put_u32(b, parts_length_at, 0x40000000);
    const std::string error = decode_error(b, b.size());
    EXPECT_NE(error.find("'ranger3d-01' #8"), std::string::npos) << error;
    EXPECT_NE(error.find("length(parts) at offset " + std::to_string(parts_length_at)), std::string::npos) << error;
    EXPECT_NE(error.find("the elements fit in the sample"), std::string::npos) << error;
  }
  {
    Bytes b = good;
    b[1] = 0x03;   // PL_CDR_LE: parameter lists, which a @final type never uses
    const std::string error = decode_error(b, b.size());
    EXPECT_NE(error.find("encapsulation 0x3 (PL_CDR_LE) is not handled"), std::string::npos) << error;
    ddsi_serdata* d = our_serdata(b, b.size());
    ASSERT_NE(d, nullptr);   // kept, so that the reader reports it; one instance for all such samples
    EXPECT_FALSE(reinterpret_cast<dds::detail::ReportSerdata*>(d)->key.valid);
    ddsi_serdata_unref(d);
  }
  {
    const Bytes b = {0x00, 0x01, 0x00, 0x03, 1, 0};   // 3 padding bytes claimed after a 2-byte body
    EXPECT_NE(decode_error(b, b.size()).find("claim 3 padding bytes after a 2-byte body"), std::string::npos)
        << decode_error(b, b.size());
  }
  EXPECT_NE(decode_error(good, 3).find("shorter than the 4-byte encapsulation header"), std::string::npos);
}

TEST_F(SertypeTest, ForgedNewFieldsAreNamed) {
  const Report r = test::sample_report(9, 2);
  ASSERT_TRUE(r.inspection.final_model);
  {
    // XCDR1: the inspection starts 8-aligned and its pose ends the body (88 bytes, no padding):
    // inspection_id 8, pass_count 4, final_model 1, padding 3, three floats 12, padding 4, pose 56.
    Bytes b = idlc_bytes(r);
    const std::size_t at = b.size() - 88 + 12;
    ASSERT_EQ(b[at], 1) << "layout assumption";
    b[at] = 7;
    const std::string error = decode_error(b, b.size());
    EXPECT_NE(error.find("'ranger3d-01' #9 (XCDR1 little-endian sample of " + std::to_string(b.size()) +
                         " bytes): inspection.final_model at offset " + std::to_string(at) +
                         ": 7. Violated constraint: a boolean is 0 (false) or 1 (true)"),
              std::string::npos)
        << error;
  }
  {
    // An unknown primitive is representable: it decodes, and validation names it. (Cyclone's
    // idlc serializer refuses to write it; sfc::dds::Writer validates before it writes.)
    Report bad = r;
    bad.parts[1].primitive = static_cast<idl::PartPrimitive>(9);
    EXPECT_EQ(ddsi_serdata_from_sample(idlc_, SDK_DATA, idl::WireSample<Report>(bad).get()), nullptr);
    const Bytes b = our_bytes(bad);
    ddsi_serdata* d = our_serdata(b, b.size());
    ASSERT_NE(d, nullptr);
    Report into;
    try {
      dds::detail::read_report(*d, into);
      ADD_FAILURE() << "read";
    } catch (const idl::MalformedSample& e) {
      EXPECT_STREQ(e.what(), "SuperquadricReport 'ranger3d-01' #9: parts[1].primitive = 9. Violated constraint: 0 "
                             "(PRIMITIVE_SUPERQUADRIC) or 1 (PRIMITIVE_PLANAR_PATCH)");
    }
    ddsi_serdata_unref(d);
  }
}

// The two kinds of topic for one name in one participant: Cyclone converts between the sertypes
// when it delivers locally, so idlc-typed C API endpoints and sfc_dds's interoperate.
TEST(ReportSertype, IdlcTypedEndpointsInTheSameParticipantInteroperate) {
  ASSERT_TRUE(dds::detail::report_sertype_enabled());
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  const char* name = dds::Topic<Report>::name();
  const dds_entity_t idlc_topic = dds::check(
      dds_create_topic(participant.handle(), idl::TopicTraits<Report>::descriptor(), name, nullptr, nullptr),
      "dds_create_topic", name);
  const dds::QosOptions qos{.transient_local = false, .history_depth = 0};
  dds::Writer<Report> writer(participant, topic, {"p"}, qos);
  dds::Reader<Report> reader(participant, topic, {"p"}, qos);
  const dds::QosPtr c_qos = dds::make_qos(qos);
  const dds::QosPtr pub_qos(dds_create_qos());
  dds::set_partitions(pub_qos.get(), {"p"});
  const dds_entity_t publisher = dds_create_publisher(participant.handle(), pub_qos.get(), nullptr);
  const dds_entity_t subscriber = dds_create_subscriber(participant.handle(), pub_qos.get(), nullptr);
  const dds_entity_t c_writer = dds::check(dds_create_writer(publisher, idlc_topic, c_qos.get(), nullptr), "w", "c");
  const dds_entity_t c_reader = dds::check(dds_create_reader(subscriber, idlc_topic, c_qos.get(), nullptr), "r", "c");
  ASSERT_TRUE(writer.wait_for_readers(2, 5s));
  ASSERT_TRUE(reader.wait_for_writers(2, 5s));

  // sfc_dds writes; the idlc reader gets the C struct Cyclone's deserializer makes of our bytes.
  const Report mine = test::sample_report(21, 3);
  writer.write(mine);
  void* samples[1] = {nullptr};
  dds_sample_info_t info;
  dds_return_t n = 0;
  for (int i = 0; i < 500 && (n = dds_take(c_reader, samples, &info, 1, 1)) == 0; ++i) dds_sleepfor(DDS_MSECS(10));
  ASSERT_EQ(n, 1);
  EXPECT_EQ(idl::from_wire(*static_cast<const sfc_report_SuperquadricReport*>(samples[0])), mine);
  dds_return_loan(c_reader, samples, n);

  // The idlc writer writes; the sfc_dds reader gets both samples (ours and its), as values.
  const Report theirs = test::sample_report(22, 1, "c-api-brick");
  const idl::WireSample<Report> wire(theirs);
  dds::check(dds_write(c_writer, wire.get()), "dds_write", "c");
  std::vector<dds::TakenSample<Report>> got;
  for (int i = 0; i < 500 && got.size() < 2; ++i) {
    if (reader.wait(10ms))
      for (auto& s : reader.take()) got.push_back(std::move(s));
  }
  ASSERT_EQ(got.size(), 2U);
  ASSERT_TRUE(got[0].value && got[1].value) << got[0].error << got[1].error;
  EXPECT_EQ(*got[0].value, mine);
  EXPECT_EQ(*got[1].value, theirs);
}

// Across a socket, with XTypes type information in discovery: an idlc-typed writer in another
// process reaches our reader, and our writer in another process reaches an idlc-typed reader.
TEST(ReportSertype, MatchesIdlcTypedEndpointsInAnotherProcess) {
  dds::Participant participant(test::loopback_participant());
  {
    test::PeerPublisher peer({.partition = "idlc-peer", .count = 3, .idlc = true});
    ASSERT_EQ(peer.read_line(), "published 3");
    dds::Topic<Report> topic(participant);
    dds::Reader<Report> reader(participant, topic, {"idlc-peer"});   // transient-local: gets the history
    std::vector<dds::TakenSample<Report>> got;
    for (int i = 0; i < 500 && got.size() < 3; ++i) {
      if (reader.wait(10ms))
        for (auto& s : reader.take()) got.push_back(std::move(s));
    }
    ASSERT_EQ(got.size(), 3U);
    for (std::size_t i = 0; i < 3; ++i) {
      ASSERT_TRUE(got[i].value) << got[i].error;
      EXPECT_EQ(*got[i].value, test::sample_report(i + 1));
    }
  }
  {
    test::PeerPublisher peer({.partition = "sfc-peer", .count = 3});
    ASSERT_EQ(peer.read_line(), "published 3");
    const dds_entity_t idlc_topic = dds::check(dds_create_topic(participant.handle(), idl::TopicTraits<Report>::descriptor(),
                                                                dds::Topic<Report>::name(), nullptr, nullptr),
                                               "dds_create_topic", "idlc");
    const dds::QosPtr qos = dds::make_qos({});
    const dds::QosPtr sub_qos(dds_create_qos());
    dds::set_partitions(sub_qos.get(), {"sfc-peer"});
    const dds_entity_t subscriber = dds_create_subscriber(participant.handle(), sub_qos.get(), nullptr);
    const dds_entity_t c_reader = dds::check(dds_create_reader(subscriber, idlc_topic, qos.get(), nullptr), "r", "c");
    std::vector<Report> got;
    for (int i = 0; i < 500 && got.size() < 3; ++i) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info;
      const dds_return_t n = dds_take(c_reader, samples, &info, 1, 1);
      if (n > 0 && info.valid_data) got.push_back(idl::from_wire(*static_cast<const sfc_report_SuperquadricReport*>(samples[0])));
      if (n > 0) dds_return_loan(c_reader, samples, n);
      else dds_sleepfor(DDS_MSECS(10));
    }
    ASSERT_EQ(got.size(), 3U);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(got[i], test::sample_report(i + 1));
    dds_delete(subscriber);
    dds_delete(idlc_topic);
  }
}

// Reports of ~300 KB arrive in ~230 fragments: the fragment chain Cyclone hands from_ser, from a
// publisher on our sertype and from one on the idlc type.
TEST(ReportSertype, FragmentedReportsFromAnotherProcessArriveIntact) {
  constexpr std::size_t kDracoBytes = 300'000;
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  for (const bool idlc : {false, true}) {
    const std::string partition = idlc ? "large-idlc" : "large-sfc";
    test::PeerPublisher peer({.partition = partition, .count = 2, .draco_bytes = kDracoBytes, .idlc = idlc});
    ASSERT_EQ(peer.read_line(), "published 2");
    dds::Reader<Report> reader(participant, topic, {partition});
    std::vector<dds::TakenSample<Report>> got;
    for (int i = 0; i < 1000 && got.size() < 2; ++i) {
      if (reader.wait(10ms))
        for (auto& s : reader.take()) got.push_back(std::move(s));
    }
    ASSERT_EQ(got.size(), 2U) << partition;
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_TRUE(got[i].value) << got[i].error;
      EXPECT_EQ(*got[i].value, test::sample_large_report(i + 1, kDracoBytes)) << partition;
    }
  }
}
