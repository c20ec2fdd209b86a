#include "sfc/superquadric/canonicalize.hpp"

#include <cmath>

namespace sfc::superquadric {
namespace {

double wrap(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

}  // namespace

Parameters canonicalize(const Parameters& in) {
  Parameters p = in;
  Eigen::Matrix3d r = p.rotation_matrix();
  const bool bent = p.bend_curvature > 0;
  if (p.size[0] < p.size[1]) {
    // New x = old y, new y = -old x (a quarter turn about z): the xy cross-section is symmetric
    // in its two axes up to their sizes, tapers and the bending plane follow the axes.
    const Eigen::Matrix3d q = (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();
    r = r * q;
    std::swap(p.size[0], p.size[1]);
    std::swap(p.taper_x, p.taper_y);
    p.bend_angle -= M_PI / 2;
  }
  const Eigen::Vector3d z = r.col(2);
  const bool flip = z.z() < -1e-12 || (std::abs(z.z()) <= 1e-12 && (z.y() < -1e-12 || (std::abs(z.y()) <= 1e-12 && z.x() < 0)));
  if (flip) {
    // Half a turn about canonical x: y -> -y, z -> -z. Tapering along z changes sign; the bending
    // plane direction (cos a, sin a) maps to (cos a, -sin a) and the arc runs the other way, which
    // the same bend reproduces.
    r = r * Eigen::Vector3d(1, -1, -1).asDiagonal();
    p.taper_x = -p.taper_x;
    p.taper_y = -p.taper_y;
    p.bend_angle = -p.bend_angle;
  }
  p.set_rotation_matrix(r);
  p.rotation = {wrap(p.rotation[0]), p.rotation[1], wrap(p.rotation[2])};
  p.bend_angle = bent ? wrap(p.bend_angle) : 0;
  return p;
}

}  // namespace sfc::superquadric
