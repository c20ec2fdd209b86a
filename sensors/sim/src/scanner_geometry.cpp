#include "sfc/sim/scanner_geometry.hpp"

#include <cmath>
#include <numbers>

namespace sfc::sim {

ScannerGeometry::ScannerGeometry(const ScannerModel& model) : model_(model) {
  const double fov = model.field_of_view_deg * std::numbers::pi / 180.0;
  rays_.reserve(static_cast<std::size_t>(model.columns));
  for (int u = 0; u < model.columns; ++u) {
    const double phi = fov * ((u + 0.5) / model.columns - 0.5);
    rays_.emplace_back(std::sin(phi), 0.0, std::cos(phi));
  }
  beta_near_ = std::atan(model.baseline / model.range_near);
  const double beta_far = std::atan(model.baseline / model.range_far);
  beta_step_ = (beta_near_ - beta_far) / (model.bins - 1);
}

double ScannerGeometry::bin_of_range(double range) const {
  return (beta_near_ - std::atan(model_.baseline / range)) / beta_step_;
}

double ScannerGeometry::range_of_bin(double bin) const {
  return model_.baseline / std::tan(beta_near_ - bin * beta_step_);
}

std::optional<std::uint16_t> ScannerGeometry::code_of_range(double range) const {
  if (!(range > 0)) return std::nullopt;
  const double code = std::round(bin_of_range(range) * model_.codes_per_bin);
  if (code < 0 || code > static_cast<double>((model_.bins - 1) * model_.codes_per_bin)) return std::nullopt;
  return static_cast<std::uint16_t>(code);
}

range::Calibration ScannerGeometry::calibration() const {
  std::vector<Eigen::Vector2f> table(static_cast<std::size_t>(model_.columns) * model_.bins);
  for (int u = 0; u < model_.columns; ++u)
    for (int b = 0; b < model_.bins; ++b) {
      const Eigen::Vector3d p = rays_[static_cast<std::size_t>(u)] * range_of_bin(b);
      table[static_cast<std::size_t>(u) * model_.bins + b] = Eigen::Vector2f(static_cast<float>(p.x()), static_cast<float>(p.z()));
    }
  return range::Calibration::lookup_table(model_.columns, model_.bins, model_.codes_per_bin, std::move(table));
}

}  // namespace sfc::sim
