#include "sfc/sim/part_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sfc::sim {
namespace {

// The vertices of superquadric::surface_mesh (each face of the box pushed radially onto the
// surface, corners and edges included), without its triangles and shared-vertex bookkeeping,
// which cost ten times more than the points; edge points come twice.
std::vector<Eigen::Vector3d> cube_sphere_points(const superquadric::Parameters& p, int n) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(6 * (n + 1) * (n + 1)));
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Eigen::Vector3d g;
          g[d] = side ? 1.0 : -1.0;
          g[(d + 1) % 3] = 2.0 * i / n - 1;
          g[(d + 2) % 3] = 2.0 * j / n - 1;
          const Eigen::Vector3d dir = g.cwiseProduct(p.size);
          out.push_back(superquadric::from_canonical(p, superquadric::radial_surface_point(p, dir)));
        }
  return out;
}

// Surface points with cells of about `spacing` on the largest extent (8 to 64 per face edge).
std::vector<Eigen::Vector3d> samples(const superquadric::Parameters& p, double spacing) {
  const double extent = 2 * p.size.maxCoeff() * (1 + std::abs(p.taper_x) + std::abs(p.taper_y));
  return cube_sphere_points(p, std::clamp(static_cast<int>(std::ceil(extent / spacing)), 8, 64));
}

// The same superquadric with every half-size grown by `d` (a close stand-in for the offset
// surface at distance d; exact for boxes along their faces).
superquadric::Parameters grown(superquadric::Parameters p, double d) {
  p.size.array() += d;
  // Bending stays valid only while the radius exceeds the cross-section.
  p.bend_curvature = std::min(p.bend_curvature, 1.0 / std::max(p.size.x(), p.size.y()));
  return p;
}

Eigen::Vector3d plane_other_axis(const Plane& pl) { return pl.normal.cross(pl.axis); }

std::vector<Eigen::Vector3d> plane_samples(const Plane& pl, double spacing) {
  const Eigen::Vector3d u = pl.axis, v = plane_other_axis(pl);
  const int nu = std::clamp(static_cast<int>(std::ceil(pl.size.x() / spacing)), 2, 400);
  const int nv = std::clamp(static_cast<int>(std::ceil(pl.size.y() / spacing)), 2, 400);
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>((nu + 1) * (nv + 1)));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j)
      out.push_back(pl.center + (pl.size.x() * (double(i) / nu - 0.5)) * u + (pl.size.y() * (double(j) / nv - 0.5)) * v);
  return out;
}

bool superquadric_overlaps_plane(const superquadric::Parameters& sq, const Plane& pl, double clearance,
                                 double spacing) {
  const Eigen::Vector3d u = pl.axis, v = plane_other_axis(pl);
  const Eigen::Vector2d half = pl.size / 2 + Eigen::Vector2d::Constant(clearance);
  // The closed surface crosses the plane inside the rectangle: samples on both sides there.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Eigen::Vector3d& p : samples(grown(sq, clearance), spacing)) {
    const Eigen::Vector3d r = p - pl.center;
    if (std::abs(r.dot(u)) > half.x() || std::abs(r.dot(v)) > half.y()) continue;
    const double d = r.dot(pl.normal);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  if (lo <= 0 && hi >= 0) return true;
  // No crossing sampled, yet the rectangle may lie wholly inside the part (a shield in a tank).
  const superquadric::Parameters g = grown(sq, clearance);
  const double step = std::max(spacing, std::min(pl.size.x(), pl.size.y()) / 40);
  for (const Eigen::Vector3d& p : plane_samples(pl, step))
    if (superquadric::log_inside_outside(g, p) < 0) return true;
  return false;
}

bool superquadrics_overlap(const superquadric::Parameters& a, const superquadric::Parameters& b, double clearance,
                           double spacing) {
  // The smaller part is sampled at `spacing`, the larger one coarser: what could hide between
  // the larger part's samples is a part small enough for its own samples to fall inside it.
  const bool a_small = a.size.maxCoeff() <= b.size.maxCoeff();
  const superquadric::Parameters& small = a_small ? a : b;
  const superquadric::Parameters& large = a_small ? b : a;
  const superquadric::Parameters large_grown = grown(large, clearance);
  for (const Eigen::Vector3d& p : samples(small, spacing))
    if (superquadric::log_inside_outside(large_grown, p) < 0) return true;
  const superquadric::Parameters small_grown = grown(small, clearance);
  for (const Eigen::Vector3d& p : samples(large, std::max(spacing, large.size.maxCoeff() / 16)))
    if (superquadric::log_inside_outside(small_grown, p) < 0) return true;
  return false;
}

}  // namespace

Box part_bounds(const Part& part) {
  Box box;
  box.lo.setConstant(std::numeric_limits<double>::infinity());
  box.hi.setConstant(-std::numeric_limits<double>::infinity());
  auto grow = [&](const Eigen::Vector3d& p) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  };
  if (part.kind == Part::Kind::plane) {
    const Plane& pl = part.plane;
    const Eigen::Vector3d u = pl.axis * pl.size.x() / 2, v = plane_other_axis(pl) * pl.size.y() / 2;
    for (double su : {-1.0, 1.0})
      for (double sv : {-1.0, 1.0}) grow(pl.center + su * u + sv * v);
  } else {
    for (const Eigen::Vector3d& p : cube_sphere_points(part.superquadric, 16)) grow(p);
  }
  return box;
}

Box parts_bounds(const std::vector<Part>& parts) {
  Box box;
  box.lo.setConstant(std::numeric_limits<double>::infinity());
  box.hi.setConstant(-std::numeric_limits<double>::infinity());
  for (const Part& part : parts) {
    const Box b = part_bounds(part);
    box.lo = box.lo.cwiseMin(b.lo);
    box.hi = box.hi.cwiseMax(b.hi);
  }
  return box;
}

bool parts_overlap(const Part& a, const Part& b, double clearance, double spacing) {
  const bool a_plane = a.kind == Part::Kind::plane, b_plane = b.kind == Part::Kind::plane;
  if (a_plane && b_plane) return false;
  if (!part_bounds(a).overlaps(part_bounds(b), clearance + 1e-9)) return false;
  if (a_plane) return superquadric_overlaps_plane(b.superquadric, a.plane, clearance, spacing);
  if (b_plane) return superquadric_overlaps_plane(a.superquadric, b.plane, clearance, spacing);
  return superquadrics_overlap(a.superquadric, b.superquadric, clearance, spacing);
}

std::vector<Box> part_bounds(const std::vector<Part>& parts) {
  std::vector<Box> boxes;
  boxes.reserve(parts.size());
  for (const Part& part : parts) boxes.push_back(part_bounds(part));
  return boxes;
}

std::optional<SurfaceAbove> surface_above(const std::vector<Part>& parts, double x, double y, double z_from,
                                          double z_to) {
  return surface_above(parts, part_bounds(parts), x, y, z_from, z_to);
}

std::optional<SurfaceAbove> surface_above(const std::vector<Part>& parts, const std::vector<Box>& boxes, double x,
                                          double y, double z_from, double z_to) {
  std::optional<SurfaceAbove> best;
  auto consider = [&](double z, std::size_t i) {
    if (z >= z_from && z <= z_to && (!best || z < best->z)) best = SurfaceAbove{z, i};
  };
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& part = parts[i];
    if (part.kind == Part::Kind::plane) {
      const Plane& pl = part.plane;
      if (std::abs(pl.normal.z()) < 1e-9) continue;  // a vertical plane has no height above a point
      const double z = pl.center.z() - (pl.normal.x() * (x - pl.center.x()) + pl.normal.y() * (y - pl.center.y())) / pl.normal.z();
      const Eigen::Vector3d r = Eigen::Vector3d(x, y, z) - pl.center;
      if (std::abs(r.dot(pl.axis)) <= pl.size.x() / 2 && std::abs(r.dot(plane_other_axis(pl))) <= pl.size.y() / 2)
        consider(z, i);
      continue;
    }
    const Box& box = boxes[i];
    if (x < box.lo.x() || x > box.hi.x() || y < box.lo.y() || y > box.hi.y()) continue;
    const double lo = std::max(z_from, box.lo.z() - 1e-3), hi = std::min(z_to, box.hi.z() + 1e-3);
    if (lo > hi || (best && lo >= best->z)) continue;
    const superquadric::Parameters& sq = part.superquadric;
    auto inside = [&](double z) { return superquadric::log_inside_outside(sq, {x, y, z}) <= 0; };
    if (inside(lo)) {
      consider(lo, i);
      continue;
    }
    // March in steps thinner than any part's wall (1.5 mm), then bisect the crossing.
    constexpr double kStep = 0.0015;
    for (double z0 = lo; z0 < hi; z0 += kStep) {
      const double z1 = std::min(hi, z0 + kStep);
      if (!inside(z1)) continue;
      double a = z0, b = z1;
      for (int k = 0; k < 30; ++k) (inside(0.5 * (a + b)) ? b : a) = 0.5 * (a + b);
      consider(b, i);
      break;
    }
  }
  return best;
}

void transform_part(Part& part, const Eigen::Isometry3d& t) {
  if (part.kind == Part::Kind::plane) {
    part.plane.center = t * part.plane.center;
    part.plane.normal = (t.linear() * part.plane.normal).normalized();
    part.plane.axis = (t.linear() * part.plane.axis).normalized();
    return;
  }
  superquadric::Parameters& sq = part.superquadric;
  sq.set_rotation_matrix(t.linear() * sq.rotation_matrix());
  sq.translation = t * sq.translation;
}

double superquadric_volume(const superquadric::Parameters& p) {
  // V = 2 a1 a2 a3 e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2) (Jaklic, Leonardis & Solina, 2000).
  auto beta = [](double x, double y) { return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y)); };
  return 2 * p.size.prod() * p.epsilon1 * p.epsilon2 * beta(p.epsilon1 / 2 + 1, p.epsilon1) *
         beta(p.epsilon2 / 2, p.epsilon2 / 2);
}

}  // namespace sfc::sim
