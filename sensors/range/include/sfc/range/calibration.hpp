// Calibration: sheet-of-light camera model, (column, range code) -> (x, z) in the laser plane.
//
// The laser plane is the sensor frame's y = 0 plane: x across the sheet (column direction), z away
// from the sensor along the sheet's axis; the laser origin is the sensor frame's origin and the
// sensor travels along its +y. A calibration is either a lookup table (one (x, z) per column and
// whole bin, linearly interpolated between bins: exact for the simulator, what a Ranger
// calibration tool produces) or a polynomial in normalized column and bin (compact, smooth). The
// calibration file is YAML (see docs/scan-format.md); a lookup table lives in a binary side file.
//
//   auto file = sfc::range::load_calibration_file("calibration.yaml");
//   std::optional<Eigen::Vector2d> xz = file.calibration.to_plane(256, 120);
//   if (xz) { Eigen::Vector3d in_sensor(xz->x(), 0.0, xz->y()); }
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace sfc::range {

class Calibration {
 public:
  enum class Model { lookup_table, polynomial };

  // table[column * bins + bin] = (x, z) of the centre of `bin` in `column`.
  static Calibration lookup_table(int columns, int bins, int codes_per_bin,
                                  std::vector<Eigen::Vector2f> table);
  // x = sum_k x_coefficients[k] * u^i v^j, likewise z, where u = 2 column/(columns-1) - 1 and
  // v = 2 bin/(bins-1) - 1, and k runs over (i, j) with i + j <= degree in the order
  // (0,0), (0,1), ..., (0,degree), (1,0), ..., (degree,0): i outer, j inner.
  static Calibration polynomial(int columns, int bins, int codes_per_bin, int degree,
                                std::vector<double> x_coefficients, std::vector<double> z_coefficients);
  static std::size_t polynomial_term_count(int degree) {
    return static_cast<std::size_t>((degree + 1) * (degree + 2) / 2);
  }

  Model model() const noexcept { return model_; }
  int columns() const noexcept { return columns_; }
  int bins() const noexcept { return bins_; }
  int codes_per_bin() const noexcept { return codes_per_bin_; }
  int degree() const noexcept { return degree_; }
  const std::vector<Eigen::Vector2f>& table() const noexcept { return table_; }
  const std::vector<double>& x_coefficients() const noexcept { return x_coefficients_; }
  const std::vector<double>& z_coefficients() const noexcept { return z_coefficients_; }

  // The laser-plane point of a range code, or nothing if the code is outside the bins (which
  // includes every image's no-measurement code 0xFFFF for 256 bins).
  std::optional<Eigen::Vector2d> to_plane(int column, std::uint16_t code) const;
  // `bin` may be fractional; assumes 0 <= column < columns and 0 <= bin <= bins - 1.
  Eigen::Vector2d at_bin(int column, double bin) const;

  // A polynomial of `degree` fitted by least squares to this calibration at every (column, bin).
  Calibration fit_polynomial(int degree) const;

  bool operator==(const Calibration&) const = default;

 private:
  Model model_ = Model::lookup_table;
  int columns_ = 0;
  int bins_ = 0;
  int codes_per_bin_ = 1;
  int degree_ = 0;
  std::vector<Eigen::Vector2f> table_;
  std::vector<double> x_coefficients_;
  std::vector<double> z_coefficients_;
};

// Constant motion of the sensor along its +y axis: what a calibration file can say about a pass
// when no per-profile poses were recorded.
struct ConstantMotion {
  double speed = 0.5;          // m/s
  double profile_rate = 500;   // profiles/s
  bool operator==(const ConstantMotion&) const = default;
};

// Everything a calibration file holds.
struct CalibrationFile {
  Calibration calibration;
  // The code that marks "no measurement" in 16-bit PGM/PNG images calibrated by this file.
  std::uint16_t no_measurement = 0xFFFF;
  std::optional<ConstantMotion> motion;
  bool operator==(const CalibrationFile&) const = default;
};

// Throws InputError naming the file, line and column of anything wrong (including the lookup
// table's binary side file: bad magic, version, size, checksum).
CalibrationFile load_calibration_file(const std::filesystem::path& yaml);
// Writes `yaml` and, for a lookup table, `<yaml stem>.lut` beside it. Throws std::runtime_error if
// a file cannot be written.
void save_calibration_file(const std::filesystem::path& yaml, const CalibrationFile& file);

}  // namespace sfc::range
