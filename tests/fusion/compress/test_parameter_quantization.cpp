#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sfc/compress/parameter_quantization.hpp"

using namespace sfc::compress;

namespace {

// Parts of a car underside: sizes 2 cm..1 m, shapes in [0.1, 1.9], any rotation, a 5 m pass.
std::vector<ParameterVector> random_parts(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> size(0.02, 1.0), shape(0.1, 1.9), angle(-M_PI, M_PI),
      position(-2.5, 2.5), taper(-1.0, 1.0), bend(0.0, 2.0);
  std::vector<ParameterVector> parts(n);
  for (auto& p : parts) {
    p = {size(rng), size(rng), size(rng), shape(rng), shape(rng), angle(rng), angle(rng), angle(rng),
         position(rng), position(rng), position(rng), taper(rng), taper(rng), bend(rng), angle(rng)};
  }
  return parts;
}

}  // namespace

TEST(CompressQuantization, ErrorIsWithinTheDocumentedBoundAndTheBoundIsTight) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto parts = random_parts(1 + seed % 8, seed);
    const QuantizedParameters q = quantize(parts);
    ASSERT_EQ(q.codes.size(), parts.size());
    for (std::size_t i = 0; i < kParameterCount; ++i) {
      double lo = 1e300, hi = -1e300;
      for (const auto& p : parts) lo = std::min(lo, p[i]), hi = std::max(hi, p[i]);
      // The step is the range over 65535 codes, up to rounding the origin down to a float.
      const double origin_slack = std::abs(lo) * std::ldexp(1.0, -23);
      EXPECT_LE(q.table.step[i], (hi - lo + origin_slack) / 65535.0 * (1 + 1e-6)) << kParameterNames[i];
      EXPECT_LE(q.table.origin[i], lo);
    }
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const ParameterVector back = dequantize(q.table, q.codes[p]);
      for (std::size_t i = 0; i < kParameterCount; ++i) {
        EXPECT_LE(std::abs(back[i] - parts[p][i]), q.table.error_bound(i) * (1 + 1e-12))
            << "seed " << seed << " part " << p << " " << kParameterNames[i];
      }
    }
  }
}

TEST(CompressQuantization, LengthsOfAPassAreKeptToTensOfMicrometres) {
  const auto parts = random_parts(4, 99);
  const QuantizedParameters q = quantize(parts);
  // 5 m of translation over 65535 codes: 76 um steps, 38 um bound.
  for (std::size_t i : {8, 9, 10}) EXPECT_LT(q.table.error_bound(i), 40e-6) << kParameterNames[i];
  for (std::size_t i : {0, 1, 2}) EXPECT_LT(q.table.error_bound(i), 8e-6) << kParameterNames[i];
}

TEST(CompressQuantization, SinglePartAndEqualValuesStayWithinBound) {
  ParameterVector p{};
  for (std::size_t i = 0; i < kParameterCount; ++i) p[i] = 0.1 * static_cast<double>(i) + 1.0 / 3.0;
  const std::vector<ParameterVector> parts = {p, p};
  const QuantizedParameters q = quantize(parts);
  const ParameterVector back = dequantize(q.table, q.codes[1]);
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    EXPECT_LE(std::abs(back[i] - p[i]), q.table.error_bound(i) * (1 + 1e-12));
    EXPECT_LT(q.table.error_bound(i), 1e-10);
  }
  const std::vector<ParameterVector> exact = {ParameterVector{0.5, 0.25}};
  const QuantizedParameters qe = quantize(exact);
  EXPECT_EQ(qe.table.step[0], 0.0F);
  EXPECT_EQ(dequantize(qe.table, qe.codes[0])[0], 0.5);
}

TEST(CompressQuantization, NonFiniteParameterIsNamed) {
  auto parts = random_parts(3, 5);
  parts[2][4] = std::nan("");
  try {
    quantize(parts);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("quantize: parts[2].epsilon2 = nan. Violated constraint: finite", 0), 0U)
        << e.what();
  }
}

TEST(CompressQuantization, NoPartsGiveAnEmptyTable) {
  const QuantizedParameters q = quantize({});
  EXPECT_TRUE(q.codes.empty());
}
