#include "sfc/range/calibration.hpp"

#include "sfc/range/binary_file.hpp"
#include "sfc/range/input_error.hpp"
#include "sfc/range/yaml_reader.hpp"

#include <Eigen/Dense>
#include <yaml-cpp/yaml.h>

#include <cassert>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace sfc::range {
namespace {

constexpr int kCalibrationFormatVersion = 1;

// Monomials u^i v^j in the documented order (i outer, j inner, i + j <= degree).
void monomials(int degree, double u, double v, double* out) {
  double ui = 1;
  std::size_t k = 0;
  for (int i = 0; i <= degree; ++i) {
    double vj = 1;
    for (int j = 0; j + i <= degree; ++j) {
      out[k++] = ui * vj;
      vj *= v;
    }
    ui *= u;
  }
}

double normalized(double value, int count) { return count > 1 ? 2.0 * value / (count - 1) - 1.0 : 0.0; }

}  // namespace

Calibration Calibration::lookup_table(int columns, int bins, int codes_per_bin, std::vector<Eigen::Vector2f> table) {
  assert(columns > 0 && bins > 1 && codes_per_bin > 0);
  assert(table.size() == static_cast<std::size_t>(columns) * static_cast<std::size_t>(bins));
  Calibration c;
  c.model_ = Model::lookup_table;
  c.columns_ = columns;
  c.bins_ = bins;
  c.codes_per_bin_ = codes_per_bin;
  c.table_ = std::move(table);
  return c;
}

Calibration Calibration::polynomial(int columns, int bins, int codes_per_bin, int degree,
                                    std::vector<double> x_coefficients, std::vector<double> z_coefficients) {
  assert(columns > 0 && bins > 1 && codes_per_bin > 0 && degree >= 0);
  assert(x_coefficients.size() == polynomial_term_count(degree));
  assert(z_coefficients.size() == polynomial_term_count(degree));
  Calibration c;
  c.model_ = Model::polynomial;
  c.columns_ = columns;
  c.bins_ = bins;
  c.codes_per_bin_ = codes_per_bin;
  c.degree_ = degree;
  c.x_coefficients_ = std::move(x_coefficients);
  c.z_coefficients_ = std::move(z_coefficients);
  return c;
}

std::optional<Eigen::Vector2d> Calibration::to_plane(int column, std::uint16_t code) const {
  if (column < 0 || column >= columns_) return std::nullopt;
  const double bin = static_cast<double>(code) / codes_per_bin_;
  if (bin > bins_ - 1) return std::nullopt;
  return at_bin(column, bin);
}

Eigen::Vector2d Calibration::at_bin(int column, double bin) const {
  assert(column >= 0 && column < columns_ && bin >= 0 && bin <= bins_ - 1);
  if (model_ == Model::lookup_table) {
    const int b0 = std::min(static_cast<int>(bin), bins_ - 2);
    const double t = bin - b0;
    const auto* row = table_.data() + static_cast<std::size_t>(column) * bins_;
    return (row[b0].cast<double>() * (1 - t) + row[b0 + 1].cast<double>() * t);
  }
  double terms[64];
  const std::size_t n = polynomial_term_count(degree_);
  assert(n <= 64);
  monomials(degree_, normalized(column, columns_), normalized(bin, bins_), terms);
  double x = 0, z = 0;
  for (std::size_t k = 0; k < n; ++k) {
    x += x_coefficients_[k] * terms[k];
    z += z_coefficients_[k] * terms[k];
  }
  return {x, z};
}

Calibration Calibration::fit_polynomial(int degree) const {
  assert(degree >= 0 && polynomial_term_count(degree) <= 64);
  const std::size_t n = polynomial_term_count(degree);
  // Normal equations are plenty: the monomials of normalized coordinates are well conditioned
  // at the degrees a triangulation curve needs (<= 6).
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  Eigen::VectorXd atx = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  Eigen::VectorXd atz = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  Eigen::VectorXd row(static_cast<Eigen::Index>(n));
  for (int c = 0; c < columns_; ++c) {
    for (int b = 0; b < bins_; ++b) {
      monomials(degree, normalized(c, columns_), normalized(b, bins_), row.data());
      const Eigen::Vector2d xz = at_bin(c, b);
      ata.selfadjointView<Eigen::Lower>().rankUpdate(row);
      atx += row * xz.x();
      atz += row * xz.y();
    }
  }
  const Eigen::MatrixXd full = ata.selfadjointView<Eigen::Lower>();
  const auto solver = full.ldlt();
  const Eigen::VectorXd x = solver.solve(atx), z = solver.solve(atz);
  return polynomial(columns_, bins_, codes_per_bin_, degree, std::vector<double>(x.data(), x.data() + n),
                    std::vector<double>(z.data(), z.data() + n));
}

CalibrationFile load_calibration_file(const std::filesystem::path& file) {
  YamlReader doc(file);
  const YAML::Node& root = doc.root();
  doc.expect_map(root, "a calibration file");
  doc.expect_keys(root, {"sfc_calibration", "columns", "bins", "codes_per_bin", "no_measurement", "model",
                         "lookup_table", "polynomial", "motion"});
  const long long version = doc.integer(root, "sfc_calibration", std::nullopt, {1, 1e9});
  if (version != kCalibrationFormatVersion)
    doc.fail(root["sfc_calibration"], "calibration format version " + std::to_string(version) +
                                          " is not supported; this reader understands version " +
                                          std::to_string(kCalibrationFormatVersion));
  const int columns = static_cast<int>(doc.integer(root, "columns", std::nullopt, {1, 65535}));
  const int bins = static_cast<int>(doc.integer(root, "bins", std::nullopt, {2, 65535}));
  const int codes_per_bin = static_cast<int>(doc.integer(root, "codes_per_bin", 1, {1, 256}));
  if (static_cast<long long>(bins - 1) * codes_per_bin > 65534)
    doc.fail(root["bins"], "bins * codes_per_bin = " + std::to_string(static_cast<long long>(bins) * codes_per_bin) +
                               ". Violated constraint: (bins - 1) * codes_per_bin <= 65534 (codes are 16-bit)");
  CalibrationFile out;
  out.no_measurement = static_cast<std::uint16_t>(doc.integer(root, "no_measurement", 65535, {0, 65535}));
  const std::string model = doc.text(root, "model", std::nullopt);
  if (model == "lookup_table") {
    if (root["polynomial"].IsDefined()) doc.fail(root["polynomial"], "'polynomial' given but model is lookup_table");
    const std::string name = doc.text(root, "lookup_table", std::nullopt);
    const std::filesystem::path table_file = file.parent_path() / name;
    const BinaryArray a = read_binary_array(table_file, ArrayKind::calibration_table);
    if (a.type != ElementType::f32 || a.dims[0] != 2 || a.dims[1] != static_cast<std::uint32_t>(bins) ||
        a.dims[2] != static_cast<std::uint32_t>(columns))
      throw InputError(table_file, 0, 0,
                       "table is " + std::to_string(a.dims[0]) + " x " + std::to_string(a.dims[1]) + " x " +
                           std::to_string(a.dims[2]) + " of element type " +
                           std::to_string(static_cast<int>(a.type)) + "; " + file.string() +
                           " needs 2 x " + std::to_string(bins) + " x " + std::to_string(columns) + " float32");
    std::vector<Eigen::Vector2f> table(static_cast<std::size_t>(columns) * bins);
    for (std::size_t i = 0; i < table.size(); ++i) {
      float xz[2];
      std::memcpy(xz, a.payload.data() + 8 * i, 8);  // little-endian hosts only (x86, ARM)
      if (!std::isfinite(xz[0]) || !std::isfinite(xz[1]))
        throw InputError(table_file, 0, 0, "entry for column " + std::to_string(i / bins) + ", bin " +
                                               std::to_string(i % bins) + " is not finite");
      table[i] = {xz[0], xz[1]};
    }
    out.calibration = Calibration::lookup_table(columns, bins, codes_per_bin, std::move(table));
  } else if (model == "polynomial") {
    if (root["lookup_table"].IsDefined()) doc.fail(root["lookup_table"], "'lookup_table' given but model is polynomial");
    const YAML::Node poly = doc.required(root, "polynomial");
    doc.expect_map(poly, "polynomial");
    doc.expect_keys(poly, {"degree", "x", "z"});
    const int degree = static_cast<int>(doc.integer(poly, "degree", std::nullopt, {0, 9}));
    const std::size_t n = Calibration::polynomial_term_count(degree);
    auto x = doc.number_list(poly, "x");
    auto z = doc.number_list(poly, "z");
    if (x.size() != n) doc.fail(poly["x"], "x has " + std::to_string(x.size()) + " coefficients; degree " +
                                               std::to_string(degree) + " needs " + std::to_string(n));
    if (z.size() != n) doc.fail(poly["z"], "z has " + std::to_string(z.size()) + " coefficients; degree " +
                                               std::to_string(degree) + " needs " + std::to_string(n));
    out.calibration = Calibration::polynomial(columns, bins, codes_per_bin, degree, std::move(x), std::move(z));
  } else {
    doc.fail(root["model"], "model = '" + model + "'. Valid models: lookup_table, polynomial");
  }
  if (const YAML::Node motion = root["motion"]; motion.IsDefined()) {
    doc.expect_map(motion, "motion");
    doc.expect_keys(motion, {"speed", "profile_rate"});
    ConstantMotion m;
    m.speed = doc.number(motion, "speed", std::nullopt, {-100, 100});
    m.profile_rate = doc.number(motion, "profile_rate", std::nullopt, {1e-3, 1e7});
    out.motion = m;
  }
  return out;
}

void save_calibration_file(const std::filesystem::path& file, const CalibrationFile& cal_file) {
  const Calibration& cal = cal_file.calibration;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "sfc_calibration" << YAML::Value << kCalibrationFormatVersion;
  out << YAML::Key << "columns" << YAML::Value << cal.columns();
  out << YAML::Key << "bins" << YAML::Value << cal.bins();
  out << YAML::Key << "codes_per_bin" << YAML::Value << cal.codes_per_bin();
  out << YAML::Key << "no_measurement" << YAML::Value << cal_file.no_measurement;
  if (cal.model() == Calibration::Model::lookup_table) {
    const std::filesystem::path table_name = file.stem().string() + ".lut";
    out << YAML::Key << "model" << YAML::Value << "lookup_table";
    out << YAML::Key << "lookup_table" << YAML::Value << table_name.string();
    BinaryArray a;
    a.kind = ArrayKind::calibration_table;
    a.type = ElementType::f32;
    a.dims = {2, static_cast<std::uint32_t>(cal.bins()), static_cast<std::uint32_t>(cal.columns())};
    a.payload.resize(cal.table().size() * 8);
    for (std::size_t i = 0; i < cal.table().size(); ++i) {
      const float xz[2] = {cal.table()[i].x(), cal.table()[i].y()};
      std::memcpy(a.payload.data() + 8 * i, xz, 8);
    }
    write_binary_array(file.parent_path() / table_name, a);
  } else {
    out << YAML::Key << "model" << YAML::Value << "polynomial";
    out << YAML::Key << "polynomial" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "degree" << YAML::Value << cal.degree();
    out << YAML::Key << "x" << YAML::Value << YAML::Flow << cal.x_coefficients();
    out << YAML::Key << "z" << YAML::Value << YAML::Flow << cal.z_coefficients();
    out << YAML::EndMap;
  }
  if (cal_file.motion) {
    out << YAML::Key << "motion" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "speed" << YAML::Value << cal_file.motion->speed;
    out << YAML::Key << "profile_rate" << YAML::Value << cal_file.motion->profile_rate;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  std::ofstream f(file, std::ios::trunc);
  f << "# SFC sheet-of-light calibration (docs/scan-format.md)\n" << out.c_str() << "\n";
  if (!f) throw std::runtime_error(file.string() + ": cannot write the file");
}

}  // namespace sfc::range
