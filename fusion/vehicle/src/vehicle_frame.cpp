#include "sfc/vehicle/vehicle_frame.hpp"

#include "mesh_measures.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace sfc::vehicle {
namespace {

constexpr double kFacingDown = 0.9;      // cos of the largest tilt a floor vertex's normal may have
constexpr double kBin = 0.005;           // m, height histogram
constexpr double kFirstBand = 0.015;     // m, around the histogram's mode
constexpr double kRefinedBand = 0.008;   // m, around the first plane fit
constexpr double kLevel = 0.99;          // cos of the largest tilt the floor may have (8 degrees)
constexpr double kElongation = 1.5;      // length over width (standard deviations) of an undercarriage

struct Plane {
  Eigen::Vector3d point, normal;  // normal facing down, towards the scanner
};

// Least-squares plane of the weighted points; the normal's sign follows `towards`.
Plane fit_plane(const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& w, const Eigen::Vector3d& towards) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double total = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) c += w[i] * pts[i], total += w[i];
  c /= total;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) cov += w[i] * (pts[i] - c) * (pts[i] - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  if (n.dot(towards) < 0) n = -n;
  return {c, n};
}

}  // namespace

VehicleFrame estimate_vehicle_frame(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& travel) {
  VehicleFrame frame;
  const auto areas = vertex_areas(mesh);
  const Eigen::Vector3d down(0, 0, -1);

  // The floor's height: the heaviest (by area) bin of downward-facing surface.
  std::map<long, double> histogram;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (!mesh.normals.empty() && mesh.normals[v].cast<double>().dot(down) > kFacingDown)
      histogram[std::lround(mesh.vertices[v].z() / kBin)] += areas[v];
  Plane plane{Eigen::Vector3d::Zero(), down};
  std::vector<Eigen::Vector3d> inliers;
  std::vector<double> weights;
  if (!histogram.empty()) {
    const auto mode = std::max_element(histogram.begin(), histogram.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    plane.point = Eigen::Vector3d(0, 0, static_cast<double>(mode->first) * kBin);
    for (double band : {kFirstBand, kRefinedBand}) {
      inliers.clear();
      weights.clear();
      for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        const Eigen::Vector3d p = mesh.vertices[v].cast<double>();
        if (mesh.normals[v].cast<double>().dot(plane.normal) > kFacingDown &&
            std::abs((p - plane.point).dot(plane.normal)) < band) {
          inliers.push_back(p);
          weights.push_back(std::max(areas[v], 1e-12));
        }
      }
      if (inliers.size() < 50) break;
      plane = fit_plane(inliers, weights, down);
    }
  }
  // Up is the floor's normal when the floor is found and level to within kLevel of the world's
  // up (a parked vehicle sits level; a tilted "floor" is a sloped panel, not the floor).
  Eigen::Vector3d up = -plane.normal;
  frame.floor_found = inliers.size() >= 50 && up.z() > kLevel;
  if (!frame.floor_found) up = Eigen::Vector3d::UnitZ();
  frame.floor_vertices = frame.floor_found ? inliers.size() : 0;

  // The long axis: the principal direction of the whole seen surface, by area, in the floor's
  // plane. A floor seen in pieces (a tunnel, a raised rear floor) has no stable axis of its own;
  // an undercarriage seen over its length does. When the surface is not clearly elongated, the
  // robot's travel decides.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double total = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) mean += areas[v] * mesh.vertices[v].cast<double>(), total += areas[v];
  mean /= std::max(total, 1e-12);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    Eigen::Vector3d d = mesh.vertices[v].cast<double>() - mean;
    d -= d.dot(up) * up;
    cov += areas[v] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d x = eig.eigenvectors().col(2);
  x = (x - x.dot(up) * up).normalized();
  const bool elongated = eig.eigenvalues()(2) > kElongation * kElongation * eig.eigenvalues()(1);
  if (!elongated || !x.allFinite()) x = (travel - travel.dot(up) * up).normalized();
  if (x.dot(travel) < 0) x = -x;
  const Eigen::Vector3d y = up.cross(x);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = up;

  // The origin: the centre of the seen extent (2 % and 98 % quantiles, so a stray vertex does not
  // move it), on the floor plane.
  std::vector<double> xs, ys;
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d d = v.cast<double>() - mean;
    xs.push_back(d.dot(x));
    ys.push_back(d.dot(y));
  }
  auto centre_of = [](std::vector<double>& s) {
    if (s.empty()) return 0.0;
    auto q = [&](double f) {
      auto it = s.begin() + static_cast<long>(f * static_cast<double>(s.size() - 1));
      std::nth_element(s.begin(), it, s.end());
      return *it;
    };
    return 0.5 * (q(0.02) + q(0.98));
  };
  Eigen::Vector3d origin = mean + centre_of(xs) * x + centre_of(ys) * y;
  if (frame.floor_found) origin -= (origin - plane.point).dot(up) * up;
  frame.vehicle_to_world.linear() = r;
  frame.vehicle_to_world.translation() = origin;

  if (frame.floor_found) {
    double ss = 0;
    for (const auto& p : inliers) ss += std::pow((p - plane.point).dot(plane.normal), 2);
    frame.floor_rms = std::sqrt(ss / static_cast<double>(inliers.size()));
  }
  return frame;
}

}  // namespace sfc::vehicle
