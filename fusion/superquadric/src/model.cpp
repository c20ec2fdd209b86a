#include "sfc/superquadric/model.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "model_math.hpp"

namespace sfc::superquadric {

using detail::Vec3;

Eigen::Matrix3d Parameters::rotation_matrix() const {
  return (Eigen::AngleAxisd(rotation[0], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rotation[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rotation[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

void Parameters::set_rotation_matrix(const Eigen::Matrix3d& r) {
  const double c = std::clamp(r(2, 2), -1.0, 1.0);
  const double theta = std::acos(c);
  double phi = 0, psi = 0;
  if (std::abs(r(0, 2)) + std::abs(r(1, 2)) > 1e-12 && std::abs(r(2, 0)) + std::abs(r(2, 1)) > 1e-12) {
    phi = std::atan2(r(1, 2), r(0, 2));
    psi = std::atan2(r(2, 1), -r(2, 0));
  } else if (c > 0) {  // theta ~ 0: only phi + psi is defined
    phi = std::atan2(r(1, 0), r(0, 0));
  } else {             // theta ~ pi: only phi - psi is defined
    phi = std::atan2(-r(0, 1), -r(0, 0));
  }
  rotation = {phi, theta, psi};
}

std::array<double, 15> Parameters::to_array() const {
  return {size[0],        size[1],        size[2],        epsilon1, epsilon2,
          rotation[0],    rotation[1],    rotation[2],    translation[0], translation[1],
          translation[2], taper_x,        taper_y,        bend_curvature, bend_angle};
}

Parameters Parameters::from_array(const std::array<double, 15>& v) {
  Parameters p;
  p.size = {v[0], v[1], v[2]};
  p.epsilon1 = v[3];
  p.epsilon2 = v[4];
  p.rotation = {v[5], v[6], v[7]};
  p.translation = {v[8], v[9], v[10]};
  p.taper_x = v[11];
  p.taper_y = v[12];
  p.bend_curvature = v[13];
  p.bend_angle = v[14];
  return p;
}

Eigen::Vector3d to_canonical(const Parameters& params, const Eigen::Vector3d& world) {
  const Eigen::Vector3d q = params.rotation_matrix().transpose() * (world - params.translation);
  Vec3<double> p{q.x(), q.y(), q.z()};
  p = detail::unbend(p, params.bend_curvature * std::cos(params.bend_angle),
                     params.bend_curvature * std::sin(params.bend_angle));
  p = detail::untaper(p, params.size[2], params.taper_x, params.taper_y);
  return {p.x, p.y, p.z};
}

Eigen::Vector3d from_canonical(const Parameters& params, const Eigen::Vector3d& c) {
  const double z = c.z();
  double x = (params.taper_x * z / params.size[2] + 1) * c.x();
  double y = (params.taper_y * z / params.size[2] + 1) * c.y();
  double zz = z;
  const double k = params.bend_curvature;
  if (k >= detail::kTinyCurvature) {
    const double ca = std::cos(params.bend_angle), sa = std::sin(params.bend_angle);
    const double r = x * ca + y * sa;
    const double gamma = k * z;
    const double s = std::sin(0.5 * gamma);
    const double shift = (1 - k * r) * 2 * s * s / k;  // R - r = (1/k - r)(1 - cos gamma)
    x += shift * ca;
    y += shift * sa;
    zz = (1 - k * r) * std::sin(gamma) / k;
  }
  return params.rotation_matrix() * Eigen::Vector3d(x, y, zz) + params.translation;
}

double log_inside_outside(const Parameters& params, const Eigen::Vector3d& world) {
  const Eigen::Vector3d c = to_canonical(params, world);
  return detail::log_inside_outside_canonical<double>({c.x(), c.y(), c.z()}, params.size[0], params.size[1],
                                                      params.size[2], params.epsilon1, params.epsilon2);
}

double inside_outside(const Parameters& params, const Eigen::Vector3d& world) {
  return std::exp(log_inside_outside(params, world));
}

double radial_distance(const Parameters& params, const Eigen::Vector3d& world) {
  const Eigen::Vector3d c = to_canonical(params, world);
  const Vec3<double> v{c.x(), c.y(), c.z()};
  const double log_f = detail::log_inside_outside_canonical<double>(v, params.size[0], params.size[1],
                                                                    params.size[2], params.epsilon1, params.epsilon2);
  return std::abs(detail::radial_residual<double>(v, log_f, params.epsilon1));
}

double signed_power(double c, double e) {
  if (c == 0) return 0;
  return std::copysign(std::pow(std::abs(c), e), c);
}

Eigen::Vector3d surface_point(const Parameters& params, double eta, double omega) {
  const double ce = signed_power(std::cos(eta), params.epsilon1);
  const Eigen::Vector3d c(params.size[0] * ce * signed_power(std::cos(omega), params.epsilon2),
                          params.size[1] * ce * signed_power(std::sin(omega), params.epsilon2),
                          params.size[2] * signed_power(std::sin(eta), params.epsilon1));
  return from_canonical(params, c);
}

Eigen::Vector3d radial_surface_point(const Parameters& params, const Eigen::Vector3d& direction) {
  const double log_f = detail::log_inside_outside_canonical<double>(
      {direction.x(), direction.y(), direction.z()}, params.size[0], params.size[1], params.size[2],
      params.epsilon1, params.epsilon2);
  return direction * std::exp(-0.5 * params.epsilon1 * log_f);
}

}  // namespace sfc::superquadric
