#include "sfc/vehicle/vehicle_model.hpp"

#include "mesh_measures.hpp"

#include <sfc/geometry/point_kd_tree.hpp>
#include <sfc/superquadric/mesh.hpp>
#include <sfc/superquadric/statistics.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <optional>

namespace sfc::vehicle {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Parameters::to_array positions.
enum : std::uint32_t {
  kA3 = 1u << 2, kE1 = 1u << 3, kE2 = 1u << 4, kTaperX = 1u << 11, kTaperY = 1u << 12, kBend = 1u << 13,
  kBendAngle = 1u << 14
};
constexpr std::uint32_t kDeformationBits = kTaperX | kTaperY | kBend | kBendAngle;

std::string positive(const char* name, double v) {
  if (v > 0) return {};
  return std::string(name) + " = " + std::to_string(v) + ". Violated constraint: " + name + " > 0";
}

struct PartPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3f> points_f;
  std::vector<std::size_t> vertices;
  double area = 0;
};

// The plane through the part, if nearly all of its area lies close to it: a sheet.
std::optional<VehiclePart> planar_patch(const PartPoints& part, const std::vector<double>& areas,
                                        const VehicleModelOptions& o) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double total = 0;
  for (std::size_t i = 0; i < part.points.size(); ++i) {
    const double w = areas[part.vertices[i]];
    c += w * part.points[i];
    total += w;
  }
  if (!(total > 0)) return std::nullopt;
  c /= total;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < part.points.size(); ++i)
    cov += areas[part.vertices[i]] * (part.points[i] - c) * (part.points[i] - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / total);
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  if (n.z() < 0) n = -n;  // up, into the vehicle: the patch's body lies above its seen face
  double near = 0;
  std::vector<double> distances;
  distances.reserve(part.points.size());
  for (std::size_t i = 0; i < part.points.size(); ++i) {
    const double d = std::abs((part.points[i] - c).dot(n));
    distances.push_back(d);
    if (d <= o.plane_tolerance) near += areas[part.vertices[i]];
  }
  if (near < o.plane_share * total) return std::nullopt;

  // The seen rectangle: the extent along the plane's principal directions.
  const Eigen::Vector3d u = eig.eigenvectors().col(2), v = n.cross(u);
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const auto& p : part.points) {
    const double pu = (p - c).dot(u), pv = (p - c).dot(v);
    u0 = std::min(u0, pu), u1 = std::max(u1, pu), v0 = std::min(v0, pv), v1 = std::max(v1, pv);
  }
  VehiclePart out;
  out.primitive = Primitive::kPlanarPatch;
  auto& q = out.parameters;
  const double half = 0.5 * o.sheet_thickness;
  q.size = {std::max(0.5 * (u1 - u0), half), std::max(0.5 * (v1 - v0), half), half};
  q.epsilon1 = q.epsilon2 = superquadric::kMinEpsilon;
  Eigen::Matrix3d r;
  r.col(0) = u;
  r.col(1) = v;
  r.col(2) = n;
  q.set_rotation_matrix(r);
  q.translation = c + 0.5 * (u0 + u1) * u + 0.5 * (v0 + v1) * v + half * n;
  out.residual = superquadric::distance_statistics(distances);
  out.inlier_fraction =
      static_cast<double>(std::count_if(distances.begin(), distances.end(), [&](double d) { return d <= o.explained_tolerance; })) /
      static_cast<double>(distances.size());
  out.seen_fraction = std::min(1.0, part.area / std::max((u1 - u0) * (v1 - v0), 1e-12));
  out.prior_mask = kA3 | kE1 | kE2 | kDeformationBits;
  return out;
}

// Share of the model's surface that has data within `tolerance`.
double seen_fraction(const superquadric::Parameters& p, const geometry::PointKdTree& tree, double tolerance) {
  const auto surface = superquadric::surface_mesh(p, 32);
  const auto samples = superquadric::sample_surface(surface, 1500);
  std::size_t seen = 0;
  for (const auto& s : samples) {
    std::uint32_t i;
    float d2;
    if (tree.nearest(s.cast<float>(), i, d2) && std::sqrt(d2) <= tolerance) ++seen;
  }
  return samples.empty() ? 0.0 : static_cast<double>(seen) / static_cast<double>(samples.size());
}

// The sheet's plane: its lower face's unit normal (up, into the vehicle) and offset along it.
std::pair<Eigen::Vector3d, double> patch_plane(const VehiclePart& p) {
  const Eigen::Vector3d n = p.parameters.rotation_matrix().col(2);
  return {n, n.dot(p.parameters.translation) - p.parameters.size.z()};
}

bool coplanar(const VehiclePart& a, const VehiclePart& b, const VehicleModelOptions& o) {
  const auto [na, da] = patch_plane(a);
  const auto [nb, db] = patch_plane(b);
  return na.dot(nb) > std::cos(o.coplanar_angle_deg * std::numbers::pi / 180) && std::abs(da - db) < 2 * o.plane_tolerance;
}

bool taper_at_bound(const superquadric::Parameters& p) {
  return std::abs(p.taper_x) > 0.95 || std::abs(p.taper_y) > 0.95;
}

VehiclePart fitted_superquadric(const PartPoints& part, const VehicleModelOptions& o) {
  superquadric::FitOptions fit = o.fit;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : part.points) centroid += p;
  centroid /= static_cast<double>(part.points.size());
  // The scanner looks up from below: its rays stay outside every part.
  fit.viewpoint = centroid - Eigen::Vector3d(0, 0, 0.35);
  fit.deformation = superquadric::Deformation::kNone;
  const auto plain = superquadric::fit_superquadric(part.points, fit);
  VehiclePart out;
  out.parameters = plain.parameters;
  out.residual = plain.residual;
  out.inlier_fraction = plain.inlier_fraction;
  out.iterations = plain.iterations;
  out.undeformed_mean = plain.residual.mean;
  out.prior_mask = kDeformationBits;
  if (o.fit.deformation == superquadric::Deformation::kNone) return out;
  // Model selection: bending alone, tapering alone, then both (as far as the options allow); the
  // best that leaves no taper at its bound must cut the mean residual by deformation_gain to be
  // kept. Bending alone explains a bent pipe that a free fit would bend and taper to the bound.
  using superquadric::Deformation;
  const Deformation allowed = o.fit.deformation;
  std::vector<Deformation> tries;
  if (allowed == Deformation::kBend || allowed == Deformation::kAll) tries.push_back(Deformation::kBend);
  if (allowed == Deformation::kTaper || allowed == Deformation::kAll) tries.push_back(Deformation::kTaper);
  if (allowed == Deformation::kAll) tries.push_back(Deformation::kAll);
  double best = (1.0 - o.deformation_gain) * plain.residual.mean;
  for (Deformation d : tries) {
    fit.deformation = d;
    // From the undeformed fit, and afresh: a bad undeformed fit (a box around a bent pipe) is no
    // start for the bent one.
    fit.initial = plain.parameters;
    auto deformed = superquadric::fit_superquadric(part.points, fit);
    fit.initial.reset();
    if (auto fresh = superquadric::fit_superquadric(part.points, fit); fresh.residual.mean < deformed.residual.mean)
      deformed = std::move(fresh);
    out.iterations += deformed.iterations;
    if (out.deformed_mean == 0 || deformed.residual.mean < out.deformed_mean) out.deformed_mean = deformed.residual.mean;
    if (taper_at_bound(deformed.parameters) || !(deformed.residual.mean < best)) continue;
    best = deformed.residual.mean;
    out.parameters = deformed.parameters;
    out.residual = deformed.residual;
    out.inlier_fraction = deformed.inlier_fraction;
    out.deformed = true;
    out.prior_mask = d == Deformation::kBend ? (kTaperX | kTaperY) : d == Deformation::kTaper ? (kBend | kBendAngle) : 0u;
  }
  return out;
}

// Cells of the footprint grid holding surface, over the cells inside the seen outline (per row of
// cells, from the first to the last occupied one).
double footprint_coverage(const geometry::TriangleMesh& mesh, double cell) {
  std::map<long, std::map<long, bool>> rows;
  for (const auto& v : mesh.vertices)
    rows[std::lround(v.y() / cell)][std::lround(v.x() / cell)] = true;
  std::size_t occupied = 0, inside = 0;
  for (const auto& [y, row] : rows) {
    occupied += row.size();
    inside += static_cast<std::size_t>(row.rbegin()->first - row.begin()->first + 1);
  }
  return inside ? static_cast<double>(occupied) / static_cast<double>(inside) : 0.0;
}

}  // namespace

double surface_distance(const VehiclePart& part, const Eigen::Vector3d& point) {
  if (part.primitive == Primitive::kSuperquadric) return superquadric::radial_distance(part.parameters, point);
  const Eigen::Vector3d q = part.parameters.rotation_matrix().transpose() * (point - part.parameters.translation);
  const Eigen::Vector3d d = q.cwiseAbs() - part.parameters.size;  // the box's signed distance
  const double outside = d.cwiseMax(0.0).norm();
  return outside > 0 ? outside : -d.maxCoeff();
}

std::string VehicleModelOptions::check() const {
  if (auto why = segmentation.check(); !why.empty()) return "segmentation: " + why;
  if (auto why = fit.validate(); !why.empty()) return "fit: " + why;
  for (auto [name, v] : {std::pair{"plane_tolerance", plane_tolerance}, {"sheet_thickness", sheet_thickness},
                         {"coverage_cell", coverage_cell}, {"seen_tolerance", seen_tolerance},
                         {"explained_tolerance", explained_tolerance}})
    if (auto why = positive(name, v); !why.empty()) return why;
  if (!(coplanar_angle_deg >= 0 && coplanar_angle_deg < 90))
    return "coplanar_angle_deg = " + std::to_string(coplanar_angle_deg) + ". Violated constraint: 0 <= coplanar_angle_deg < 90";
  if (!(plane_share > 0 && plane_share <= 1))
    return "plane_share = " + std::to_string(plane_share) + ". Violated constraint: 0 < plane_share <= 1";
  if (!(deformation_gain >= 0 && deformation_gain < 1))
    return "deformation_gain = " + std::to_string(deformation_gain) + ". Violated constraint: 0 <= deformation_gain < 1";
  if (min_part_vertices < 11)
    return "min_part_vertices = " + std::to_string(min_part_vertices) + ". Violated constraint: min_part_vertices >= 11";
  return {};
}

VehicleModel build_vehicle_model(geometry::TriangleMesh surface, const Eigen::Vector3d& travel,
                                 const VehicleModelOptions& o) {
  if (auto why = o.check(); !why.empty()) throw std::invalid_argument("VehicleModelOptions: " + why);
  VehicleModel model;
  model.frame = estimate_vehicle_frame(surface, travel);
  const Eigen::Isometry3f to_vehicle = model.frame.world_to_vehicle().cast<float>();
  for (auto& v : surface.vertices) v = to_vehicle * v;
  for (auto& n : surface.normals) n = to_vehicle.linear() * n;
  model.mesh = std::move(surface);
  auto& mesh = model.mesh;
  if (mesh.vertex_count() == 0) return model;

  auto t0 = Clock::now();
  auto segmentation = geometry::segment_parts(mesh, o.segmentation);
  mesh.vertex_labels = std::move(segmentation.vertex_labels);
  mesh.face_labels = std::move(segmentation.face_labels);
  model.segmentation_ms = ms_since(t0);

  t0 = Clock::now();
  const auto areas = vertex_areas(mesh);
  for (double a : areas) model.seen_area += a;
  model.coverage = footprint_coverage(mesh, o.coverage_cell);
  std::map<int, PartPoints> parts;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const int label = mesh.vertex_labels[v];
    if (label < 0) continue;
    auto& part = parts[label];
    part.points.push_back(mesh.vertices[v].cast<double>());
    part.points_f.push_back(mesh.vertices[v]);
    part.vertices.push_back(v);
    part.area += areas[v];
  }
  std::vector<std::uint8_t> explained(mesh.vertex_count(), 0);
  for (auto& [label, part] : parts) {
    if (part.points.size() < o.min_part_vertices) {
      for (std::size_t v : part.vertices) mesh.vertex_labels[v] = -1;
      continue;
    }
    VehiclePart fitted;
    if (auto patch = planar_patch(part, areas, o)) {
      fitted = *patch;
    } else {
      fitted = fitted_superquadric(part, o);
      const geometry::PointKdTree tree(part.points_f);
      fitted.seen_fraction = seen_fraction(fitted.parameters, tree, o.seen_tolerance);
    }
    fitted.label = label;
    fitted.point_count = part.points.size();
    fitted.area = part.area;
    model.parts.push_back(fitted);
  }
  // Pieces of one sheet that something in front of it cut apart (a heat shield on both sides of
  // the converter under it) are one part: coplanar patches are joined and fitted again as one.
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    if (model.parts[i].primitive != Primitive::kPlanarPatch) continue;
    for (std::size_t j = i + 1; j < model.parts.size();) {
      if (model.parts[j].primitive != Primitive::kPlanarPatch || !coplanar(model.parts[i], model.parts[j], o)) {
        ++j;
        continue;
      }
      PartPoints& keep = parts[model.parts[i].label];
      const PartPoints& gone = parts[model.parts[j].label];
      keep.points.insert(keep.points.end(), gone.points.begin(), gone.points.end());
      keep.points_f.insert(keep.points_f.end(), gone.points_f.begin(), gone.points_f.end());
      keep.vertices.insert(keep.vertices.end(), gone.vertices.begin(), gone.vertices.end());
      keep.area += gone.area;
      for (std::size_t v : gone.vertices) mesh.vertex_labels[v] = model.parts[i].label;
      model.parts.erase(model.parts.begin() + static_cast<long>(j));
      // Still a sheet: every piece was one, on this plane, so the share near it holds.
      if (auto joined = planar_patch(keep, areas, o)) {
        const int label = model.parts[i].label;
        model.parts[i] = *joined;
        model.parts[i].label = label;
        model.parts[i].point_count = keep.points.size();
        model.parts[i].area = keep.area;
      }
    }
  }
  for (const auto& part : model.parts)
    for (std::size_t k = 0; k < parts[part.label].vertices.size(); ++k)
      explained[parts[part.label].vertices[k]] = surface_distance(part, parts[part.label].points[k]) <= o.explained_tolerance;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    const int a = mesh.vertex_labels[tri[0]], b = mesh.vertex_labels[tri[1]], c = mesh.vertex_labels[tri[2]];
    mesh.face_labels[t] = (a == b || a == c) ? a : (b == c ? b : a);  // the majority, as segmentation labels faces
  }
  model.unexplained_vertices =
      static_cast<std::size_t>(std::count(explained.begin(), explained.end(), std::uint8_t{0}));
  model.fitting_ms = ms_since(t0);
  return model;
}

}  // namespace sfc::vehicle
