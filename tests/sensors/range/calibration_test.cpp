#include "test_support.hpp"

#include <sfc/range/calibration.hpp>
#include <sfc/range/input_error.hpp>

#include <gtest/gtest.h>

namespace sfc::range {
namespace {

using testing::fan_calibration;
using testing::scratch_dir;
using testing::write_text;

TEST(Calibration, LookupTableInterpolatesBetweenBins) {
  const Calibration cal = fan_calibration(8, 11);
  const Eigen::Vector2d a = cal.at_bin(3, 4), b = cal.at_bin(3, 5);
  const Eigen::Vector2d mid = cal.at_bin(3, 4.5);
  EXPECT_NEAR((mid - (a + b) / 2).norm(), 0.0, 1e-7);
  EXPECT_NEAR(cal.at_bin(3, 10).norm(), 0.6, 1e-6);
  EXPECT_NEAR(cal.at_bin(3, 0).norm(), 0.1, 1e-6);
}

TEST(Calibration, CodesOutsideTheBinsHaveNoPoint) {
  const Calibration cal = fan_calibration(8, 256);
  EXPECT_TRUE(cal.to_plane(0, 255).has_value());
  EXPECT_FALSE(cal.to_plane(0, 256).has_value());
  EXPECT_FALSE(cal.to_plane(0, 0xFFFF).has_value());
  EXPECT_FALSE(cal.to_plane(8, 0).has_value());
  EXPECT_FALSE(cal.to_plane(-1, 0).has_value());
}

TEST(Calibration, PolynomialEvaluatesTheDocumentedTermOrder) {
  // degree 1: terms (0,0)=1, (0,1)=v, (1,0)=u.
  const Calibration cal = Calibration::polynomial(3, 3, 1, 1, {1.0, 2.0, 3.0}, {0.0, 0.0, 1.0});
  // column 2 -> u = 1, bin 0 -> v = -1: x = 1 - 2 + 3 = 2, z = 1.
  EXPECT_NEAR(cal.at_bin(2, 0).x(), 2.0, 1e-12);
  EXPECT_NEAR(cal.at_bin(2, 0).y(), 1.0, 1e-12);
  EXPECT_NEAR(cal.at_bin(0, 2).x(), 1.0 + 2.0 - 3.0, 1e-12);
}

TEST(Calibration, PolynomialFitOfAFanIsWithinATenthOfAMillimetre) {
  const Calibration lut = fan_calibration(64, 32);
  const Calibration poly = lut.fit_polynomial(6);
  double worst = 0;
  for (int c = 0; c < 64; ++c)
    for (int b = 0; b < 32; ++b) worst = std::max(worst, (poly.at_bin(c, b) - lut.at_bin(c, b)).norm());
  EXPECT_LT(worst, 1e-4);
}

TEST(Calibration, LookupTableFileRoundTripsExactly) {
  const auto dir = scratch_dir("lut");
  CalibrationFile file{fan_calibration(16, 20), 0, ConstantMotion{0.25, 400}};
  save_calibration_file(dir / "cal.yaml", file);
  EXPECT_TRUE(std::filesystem::exists(dir / "cal.lut"));
  const CalibrationFile back = load_calibration_file(dir / "cal.yaml");
  EXPECT_EQ(back, file);
}

TEST(Calibration, PolynomialFileRoundTripsExactly) {
  const auto dir = scratch_dir("poly");
  CalibrationFile file{fan_calibration(16, 20).fit_polynomial(3), 65535, std::nullopt};
  save_calibration_file(dir / "cal.yaml", file);
  const CalibrationFile back = load_calibration_file(dir / "cal.yaml");
  EXPECT_EQ(back, file);
  EXPECT_EQ(back.calibration.model(), Calibration::Model::polynomial);
}

void expect_error(const std::filesystem::path& file, const std::string& needle, int line = -1) {
  try {
    load_calibration_file(file);
    ADD_FAILURE() << "no error for " << file;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos) << e.what();
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

TEST(Calibration, BadFilesNameTheFileLineAndWhatIsValid) {
  const auto dir = scratch_dir("bad");
  write_text(dir / "typo.yaml",
             "sfc_calibration: 1\ncolumns: 4\nbins: 3\nmodle: polynomial\n");
  expect_error(dir / "typo.yaml", "unknown key 'modle'. Did you mean 'model'?", 4);
  write_text(dir / "range.yaml", "sfc_calibration: 1\ncolumns: 4\nbins: -3\nmodel: polynomial\n");
  expect_error(dir / "range.yaml", "bins = -3. Violated constraint: 2 <= bins <= 65535", 3);
  write_text(dir / "terms.yaml",
             "sfc_calibration: 1\ncolumns: 4\nbins: 3\nmodel: polynomial\npolynomial: {degree: 1, x: [1, 2], z: [1, 2, 3]}\n");
  expect_error(dir / "terms.yaml", "x has 2 coefficients; degree 1 needs 3", 5);
  write_text(dir / "model.yaml", "sfc_calibration: 1\ncolumns: 4\nbins: 3\nmodel: spline\n");
  expect_error(dir / "model.yaml", "Valid models: lookup_table, polynomial", 4);
  write_text(dir / "syntax.yaml", "sfc_calibration: 1\ncolumns: [4\n");
  expect_error(dir / "syntax.yaml", "YAML syntax error");
  write_text(dir / "version.yaml", "sfc_calibration: 7\ncolumns: 4\nbins: 3\nmodel: polynomial\n");
  expect_error(dir / "version.yaml", "version 7 is not supported", 1);
  expect_error(dir / "missing.yaml", "cannot open");
}

TEST(Calibration, ACorruptLookupTableSideFileIsNamed) {
  const auto dir = scratch_dir("corrupt");
  save_calibration_file(dir / "cal.yaml", CalibrationFile{fan_calibration(4, 5), 0xFFFF, std::nullopt});
  {
    std::fstream f(dir / "cal.lut", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(60);
    f.put('\x7f');
  }
  try {
    load_calibration_file(dir / "cal.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file().filename(), "cal.lut");
    EXPECT_NE(std::string(e.what()).find("corrupt payload"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sfc::range
