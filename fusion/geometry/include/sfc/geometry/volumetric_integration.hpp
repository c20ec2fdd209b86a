// Fusing several registered passes into one mesh without duplicated layers: a truncated signed
// distance volume (Curless & Levoy 1996) updated along each sensor ray, then an iso-surface.
//
// Each valid pixel's ray, from its sensor origin through the measured point, walks the voxels
// within `truncation` of the point (3-D DDA, each voxel once per ray) and adds the signed distance
// along the ray (positive in front of the surface, towards the sensor) to a running weighted
// average. Voxels live in sparse 8^3 blocks, so memory follows the surface, not the bounding box.
// The zero level set is extracted with Surface Nets (one vertex per surface cell, at the mean of
// its edge crossings; one quad per sign-changing voxel edge), which needs no case tables and gives
// well-shaped, consistently oriented triangles. Only voxels observed at least `min_weight` times
// take part, so the unobserved space around a scan never makes phantom surfaces.
//
//   sfc::geometry::TsdfVolume volume({.voxel_size = 0.004f});
//   for (std::size_t i = 0; i < passes.size(); ++i) volume.integrate(passes[i], poses[i]);
//   sfc::geometry::TriangleMesh mesh = volume.extract_mesh();
#pragma once

#include "sfc/geometry/organized_grid.hpp"
#include "sfc/geometry/triangle_mesh.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sfc::geometry {

struct IntegrationOptions {
  float voxel_size = 0.004f;  // in the grids' units; about the pixel spacing or a little more
  float truncation = 0.f;     // 0: three voxels
  float min_weight = 1.f;     // observations a voxel needs to count in the iso-surface
  std::string check() const;
};

class TsdfVolume {
 public:
  // Throws std::invalid_argument on bad options.
  explicit TsdfVolume(const IntegrationOptions& options);
  ~TsdfVolume();
  TsdfVolume(TsdfVolume&&) noexcept;
  TsdfVolume& operator=(TsdfVolume&&) noexcept;

  // `pose` maps the grid's points and sensor origins into the volume's (world) frame.
  // Throws std::invalid_argument when grid.check() fails.
  void integrate(const OrganizedGrid& grid, const Eigen::Matrix4d& pose = Eigen::Matrix4d::Identity());
  // The iso-surface, with vertex normals towards the sensors.
  TriangleMesh extract_mesh() const;

  std::size_t block_count() const;
  std::size_t rays_integrated() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Convenience: integrate every pass and extract. `progress(done, total)` is called after each pass.
TriangleMesh integrate_passes(const std::vector<OrganizedGrid>& passes, const std::vector<Eigen::Matrix4d>& poses,
                              const IntegrationOptions& options,
                              const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace sfc::geometry
