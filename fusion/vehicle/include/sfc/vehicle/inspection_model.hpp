// One inspection's surface: the range images of every pass, placed in one frame, registered and
// fused into one mesh (seed paper §2.1: eleven passes under a vehicle integrated into one model).
//
// Images arrive as organized grids already placed by the sensor's per-profile poses (odometry,
// which bumps and holes corrupt). The first pass is the anchor. Every image of a later pass is
// refined by point-to-plane ICP onto the passes before it, so an image keeps its own correction:
// a bump spoils the image it falls in, not the whole pass. Its points are sampled evenly over
// normal directions, and what its points cannot fix (sliding along the floor, along a pipe) keeps
// its odometry. Each image is then integrated into a
// truncated signed distance volume along its sensor rays, so after any image the fused surface
// can be extracted; the last extraction after the inspection's last image is the model.
//
//   sfc::vehicle::InspectionModel model(options);
//   for (auto& [grid, pass] : images) model.add_image(grid, pass);   // as profiles arrive
//   sfc::geometry::TriangleMesh surface = model.extract();           // after a pass, or at the end
#pragma once

#include <sfc/geometry/icp.hpp>
#include <sfc/geometry/organized_grid.hpp>
#include <sfc/geometry/triangle_mesh.hpp>
#include <sfc/geometry/volumetric_integration.hpp>

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sfc::vehicle {

struct InspectionOptions {
  geometry::IntegrationOptions integration = default_integration();
  bool register_passes = true;     // false: trust the sensor's poses
  geometry::IcpOptions icp = default_icp();
  int registration_stride = 3;     // ICP clouds take every n-th pixel in rows and columns
  double min_registration_overlap = 0.2;  // below: the image keeps its odometry pose
  int min_component_vertices = 200;       // extracted pieces smaller than this are dropped
  std::string check() const;

  static geometry::IntegrationOptions default_integration() {
    geometry::IntegrationOptions o;
    o.voxel_size = 0.003f;  // 4 mm: a heat shield 15 mm under the floor pan blurs into it
    return o;
  }
  static geometry::IcpOptions default_icp() {
    geometry::IcpOptions o;
    o.max_correspondence_distance = 0.04;  // bumps of the shipped scenes move an image ~1-2 cm
    o.max_iterations = 40;
    o.min_constraint_ratio = 0.02;  // what the floor or a pipe's axis leaves open stays odometry's
    return o;
  }
};

// What registration did to one image.
struct ImageRegistration {
  std::uint32_t pass = 0;
  bool registered = false;  // false: anchor pass, registration off, or too little overlap
  double rms = 0;           // m, point-to-plane residual after ICP
  double overlap = 0;
  Eigen::Matrix4d correction = Eigen::Matrix4d::Identity();  // applied on top of the sensor's poses
};

class InspectionModel {
 public:
  // Throws std::invalid_argument on bad options.
  explicit InspectionModel(const InspectionOptions& options = {});
  ~InspectionModel();
  InspectionModel(InspectionModel&&) noexcept;
  InspectionModel& operator=(InspectionModel&&) noexcept;

  // Adds one image of pass `pass` (points and ray origins in the brick frame). Throws
  // std::invalid_argument when grid.check() fails.
  ImageRegistration add_image(const geometry::OrganizedGrid& grid, std::uint32_t pass);

  // The fused surface so far, in the brick frame, with vertex normals towards the scanner and
  // pieces under min_component_vertices removed.
  geometry::TriangleMesh extract() const;

  std::size_t images() const;
  std::size_t passes() const;              // distinct pass indices seen
  std::size_t images_registered() const;
  double registration_rms() const;         // mean over registered images; 0 when none
  Eigen::Vector3d travel_direction() const;  // mean direction the sensor moved, unit (x when unknown)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfc::vehicle
