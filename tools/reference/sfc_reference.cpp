// sfc-reference: a brick's vehicle references (docs/threat.md), by hand.
//
//   sfc reference list DIR                          the vehicles DIR holds a reference of
//   sfc reference show DIR VEHICLE                  where it came from, its points and extent
//   sfc reference record DIR VEHICLE MODEL.ply      a vehicle model (vehicle frame; e.g. what
//                                                   `sfc listen --out` wrote) becomes the reference
//   sfc reference merge DIR VEHICLE MODEL.ply...    several clean models registered onto the first
//                                                   and joined: a reference that saw more
//   sfc reference diff DIR VEHICLE MODEL.ply        the threat check of a model against it
// Exit codes: 0 ok (diff: clean), 1 error, 2 usage, 3 diff found something (alarm or warning).
#include <sfc/geometry/geometry_io_error.hpp>
#include <sfc/geometry/mesh_io.hpp>
#include <sfc/geometry/normals.hpp>
#include <sfc/geometry/point_io.hpp>
#include <sfc/geometry/point_sampling.hpp>
#include <sfc/threat/check.hpp>
#include <sfc/threat/reference_store.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace {

// A model file as the check samples it: a mesh gets vertex normals if it has none; a point cloud
// must bring its own.
sfc::geometry::PointCloud model_surface(const std::string& path, double spacing) {
  const bool ply = std::filesystem::path(path).extension() == ".ply";
  auto mesh = ply ? sfc::geometry::read_mesh(path) : sfc::geometry::TriangleMesh{};
  if (mesh.triangle_count() > 0) {
    if (!mesh.has_normals()) sfc::geometry::compute_vertex_normals(mesh);
    return sfc::threat::sample_underside(mesh, spacing);
  }
  auto cloud = sfc::geometry::read_points(path);
  if (!cloud.has_normals()) throw std::runtime_error(path + ": points without normals; valid: a mesh, or points with nx ny nz");
  return sfc::geometry::voxel_sample(cloud, spacing);
}

int run(int argc, char** argv) {
  CLI::App app{"A brick's vehicle references: list, show, record, merge, diff (sfc reference)"};
  app.set_version_flag("--version", "sfc-reference " SFC_VERSION);
  app.require_subcommand(1);
  std::string dir, vehicle;
  std::vector<std::string> models;
  double spacing = 0.005;
  auto* list = app.add_subcommand("list", "the vehicles the directory holds a reference of");
  list->add_option("DIR", dir, "references directory")->required();
  auto* show = app.add_subcommand("show", "a reference's origin, points and extent");
  auto* record = app.add_subcommand("record", "make a vehicle model the vehicle's reference");
  auto* merge = app.add_subcommand("merge", "register clean models onto the first and join them into the reference");
  auto* diff = app.add_subcommand("diff", "the threat check of a model against the vehicle's reference");
  for (auto* c : {show, record, merge, diff}) {
    c->add_option("DIR", dir, "references directory")->required();
    c->add_option("VEHICLE", vehicle, "vehicle id")->required();
  }
  record->add_option("MODEL", models, "vehicle model (PLY mesh or points with normals, vehicle frame)")->required()->expected(1);
  merge->add_option("MODEL", models, "vehicle models of clean inspections")->required()->expected(1, -1);
  diff->add_option("MODEL", models, "vehicle model to check")->required()->expected(1);
  for (auto* c : {record, merge, diff}) c->add_option("--spacing", spacing, "metres between surface points (0.005)");
  CLI11_PARSE(app, argc, argv);

  sfc::threat::ReferenceStore store(dir);
  if (*list) {
    for (const auto& id : store.vehicles()) std::cout << id << "\n";
    return 0;
  }
  if (*show) {
    const auto r = store.load(vehicle);
    if (!r) throw std::runtime_error("no reference of " + vehicle + " in " + dir);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const auto& p : r->surface.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    std::printf("%s: from inspection %llu (%u passes), %zu points, extent %.2f x %.2f x %.2f m\n", r->vehicle_id.c_str(),
                static_cast<unsigned long long>(r->inspection_id), r->passes, r->surface.size(), hi.x() - lo.x(),
                hi.y() - lo.y(), hi.z() - lo.z());
    return 0;
  }
  if (*record) {
    sfc::threat::Reference r;
    r.vehicle_id = vehicle;
    r.surface = model_surface(models.front(), spacing);
    store.save(r);
    std::printf("%s: reference recorded from %s, %zu points\n", vehicle.c_str(), models.front().c_str(), r.surface.size());
    return 0;
  }
  if (*merge) {
    sfc::threat::Reference r;
    r.vehicle_id = vehicle;
    sfc::geometry::PointCloud joined = model_surface(models.front(), spacing);
    for (std::size_t i = 1; i < models.size(); ++i) {
      const auto next = model_surface(models[i], spacing);
      const auto check = sfc::threat::check_underside(joined, next);
      if (!check.registered)
        throw std::runtime_error(models[i] + ": does not register onto " + models.front() + " (" + check.summary() + ")");
      if (!check.findings.empty())
        throw std::runtime_error(models[i] + ": not the same vehicle as the others: " + check.summary());
      const Eigen::Matrix3f R = check.registration.topLeftCorner<3, 3>().cast<float>();
      const Eigen::Vector3f t = check.registration.topRightCorner<3, 1>().cast<float>();
      for (std::size_t k = 0; k < next.size(); ++k) {
        joined.positions.push_back(R * next.positions[k] + t);
        joined.normals.push_back(R * next.normals[k]);
      }
      joined = sfc::geometry::voxel_sample(joined, spacing);
    }
    r.surface = std::move(joined);
    store.save(r);
    std::printf("%s: reference merged from %zu models, %zu points\n", vehicle.c_str(), models.size(), r.surface.size());
    return 0;
  }
  const auto r = store.load(vehicle);
  if (!r) throw std::runtime_error("no reference of " + vehicle + " in " + dir);
  const auto result = sfc::threat::check_underside(r->surface, model_surface(models.front(), spacing));
  std::printf("%s %s: %s\n", sfc::threat::level_name(result.level), vehicle.c_str(), result.summary().c_str());
  for (const auto& f : result.findings) std::printf("  %s\n", f.describe().c_str());
  return result.level == sfc::threat::Level::kInfo ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sfc-reference: %s\n", e.what());
    return 1;
  }
}
