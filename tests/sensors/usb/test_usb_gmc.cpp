// The GQ GMC-300/320 reply parsing and the CH340 line settings, without a device.
#include <gtest/gtest.h>

#include <string_view>

#include "sfc/usb/ch340.hpp"
#include "sfc/usb/gmc_protocol.hpp"

namespace {

namespace gmc = sfc::usb::gmc;
namespace ch340 = sfc::usb::ch340;

std::span<const uint8_t> bytes(std::string_view s) { return {reinterpret_cast<const uint8_t*>(s.data()), s.size()}; }

TEST(UsbGmc, VersionReplySplitsModelAndFirmware) {
  auto v = gmc::parse_version(bytes("GMC-320Re 4.20"));
  ASSERT_TRUE(v);
  EXPECT_EQ(v->model, "GMC-320");
  EXPECT_EQ(v->firmware, "Re 4.20");
  auto old = gmc::parse_version(bytes("GMC-300Re 3.20"));
  ASSERT_TRUE(old);
  EXPECT_EQ(old->model, "GMC-300");
}

TEST(UsbGmc, BadVersionRepliesSayWhatIsWrong) {
  std::string why;
  EXPECT_FALSE(gmc::parse_version(bytes("GMC-320Re"), &why));
  EXPECT_EQ(why, "GMC version reply has 9 bytes, expected 14");
  EXPECT_FALSE(gmc::parse_version(bytes("XYZ-320Re 4.20"), &why));
  EXPECT_NE(why.find("does not start with 'GMC-'"), std::string::npos) << why;
  EXPECT_FALSE(gmc::parse_version(bytes(std::string_view("GMC-320Re\x01" "4.20", 14)), &why));
  EXPECT_NE(why.find("non-printable"), std::string::npos) << why;
}

TEST(UsbGmc, CpmIsBigEndian) {
  const uint8_t reply[2] = {0x01, 0x2C};
  EXPECT_EQ(gmc::parse_cpm(reply), 300);
  std::string why;
  EXPECT_FALSE(gmc::parse_cpm(std::span<const uint8_t>(reply, 1), &why));
  EXPECT_EQ(why, "GMC CPM reply has 1 bytes, expected 2");
}

TEST(UsbGmc, HeartbeatMasksTheReservedBitsAndPairsAcrossSplits) {
  EXPECT_EQ(gmc::heartbeat_cps(0xC0, 0x05), 5);
  EXPECT_EQ(gmc::heartbeat_cps(0x3F, 0xFF), 16383);
  gmc::HeartbeatDecoder d;
  std::vector<uint16_t> got;
  auto take = [&](uint16_t c) { got.push_back(c); };
  const uint8_t a[3] = {0x00, 0x07, 0x80};
  const uint8_t b[3] = {0x0C, 0x00, 0x01};
  d.feed(a, take);
  EXPECT_TRUE(d.mid_sample());
  d.feed(b, take);
  EXPECT_EQ(got, (std::vector<uint16_t>{7, 12, 1}));
}

TEST(UsbGmc, Ch340DivisorFor57600MatchesTheChipsClockTree) {
  auto d = ch340::baud_divisor(57600);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->prescaler, 0x87);  // no-FIFO-wait bit, clock factor 1, prescaler 3: 12 MHz
  EXPECT_EQ(d->divisor, 0x30);    // 256 - 208
  EXPECT_NEAR(d->actual_baud, 12e6 / 208, 1e-6);
  auto slow = ch340::baud_divisor(9600);
  ASSERT_TRUE(slow);
  EXPECT_NEAR(slow->actual_baud, 9600, 0.02 * 9600);
  auto fast = ch340::baud_divisor(115200);
  ASSERT_TRUE(fast);
  EXPECT_NEAR(fast->actual_baud, 115200, 0.02 * 115200);
  EXPECT_FALSE(ch340::baud_divisor(0));
}

TEST(UsbGmc, Ch340SetupSequenceIsTheDocumentedOne) {
  auto r = ch340::setup_requests(57600);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].request_type, 0xC0);
  EXPECT_EQ(r[0].request, 0x5F);
  EXPECT_EQ(r[0].length, 2);
  EXPECT_EQ(r[1].request, 0xA1);
  EXPECT_EQ(r[2].request, 0x9A);
  EXPECT_EQ(r[2].value, 0x1312);
  EXPECT_EQ(r[2].index, 0x3087);
  EXPECT_EQ(r[3].value, 0x2518);
  EXPECT_EQ(r[3].index, 0x00C3);
  EXPECT_EQ(r[4].request, 0xA4);
  EXPECT_EQ(r[4].value, 0x9F);
  EXPECT_THROW(ch340::setup_requests(0), std::invalid_argument);
}

}  // namespace
