// The threat check: is there something under this vehicle that was not there before?
//
// An inspection's underside is registered onto the vehicle's reference: first coarsely, by the
// yaw, shift and height that best overlay the two undersides on a coarse grid (a search over
// +-max_yaw_deg and +-max_shift: where the vehicle parked and how its frame was estimated may
// differ that much), then robustly by ICP (its outlier cut drops the very object it is looking
// for, and the degeneracy guard keeps the floor from sliding). The two are then compared cell by
// cell as the scanner sees them (underside.hpp):
//  * added: the inspection's surface stands lower than the reference's by more than the
//    threshold, i.e. in space the reference saw empty (a package against the floor pan, a box
//    beside the exhaust, whatever part it was fitted into);
//  * missing: it stands higher, i.e. the scanner now sees past where the reference had a surface
//    (a heat shield or muffler taken away).
// The threshold is not a hand-set distance: it is `noise_sigmas` robust standard deviations of
// the height differences over every cell both saw (the registration's and both scans' noise
// together, measured on this very pair), floored at `min_threshold`. Flagged cells are opened
// (eroded and dilated by `open_cells`) so that the slivers a residual misregistration leaves
// along part edges vanish while an object survives, then grouped into 4-connected findings;
// findings under `min_area_m2` or `min_volume_m3` are dropped. Cells only one scan saw are
// coverage differences, counted, never findings.
//
//   auto result = sfc::threat::check_underside(reference_surface, inspection_surface);
//   if (result.level == sfc::threat::Level::kAlarm) raise(result.summary());
#pragma once

#include <sfc/geometry/icp.hpp>
#include <sfc/geometry/point_cloud.hpp>
#include <sfc/geometry/triangle_mesh.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sfc::threat {

struct CheckOptions {
  double cell = 0.01;               // m, underside grid
  double noise_sigmas = 6;          // threshold in robust standard deviations of the differences
  double min_threshold = 0.008;     // m
  int open_cells = 1;               // erosion and dilation of the flagged cells
  double min_area_m2 = 0.002;       // 20 cells of 1 cm: smaller findings are dropped
  double min_volume_m3 = 2e-5;      // 0.02 L
  std::size_t registration_points = 6000;  // normal-space sampled from the inspection
  double coarse_cell = 0.04;        // m, the coarse search's grid
  double max_yaw_deg = 15;          // the coarse search's range, in 1 degree steps
  double max_shift = 0.4;           // m, in x and y
  geometry::IcpOptions icp = default_icp();
  double max_registration_rms = 0.004;     // m: worse is a registration failure (a warning)
  double min_registration_overlap = 0.3;
  std::string check() const;

  static geometry::IcpOptions default_icp() {
    geometry::IcpOptions o;
    o.max_correspondence_distance = 0.05;
    o.max_iterations = 50;
    o.min_constraint_ratio = 0.02;
    return o;
  }
};

enum class Level : int { kInfo = 0, kWarning = 1, kAlarm = 2 };  // sfc_alarm_level's values
const char* level_name(Level level);

struct Finding {
  enum class Kind { kAdded, kMissing } kind = Kind::kAdded;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // reference's vehicle frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    // x and y extent, largest height difference
  double area_m2 = 0, volume_m3 = 0;
  double confidence = 0;  // 0..1: how far above the threshold its median difference stands
  // "added 0.12 x 0.06 x 0.05 m (0.31 L) at (1.21, -0.30, -0.04) m, confidence 0.93"
  std::string describe() const;
};

struct CheckResult {
  Level level = Level::kInfo;
  std::vector<Finding> findings;  // added first, then missing; largest volume first in each
  bool registered = false;        // false: the registration failed, and the result says so
  Eigen::Matrix4d registration = Eigen::Matrix4d::Identity();  // inspection -> reference
  Eigen::Matrix4d coarse = Eigen::Matrix4d::Identity();        // the coarse search's, before ICP
  double registration_rms = 0, registration_overlap = 0;
  double noise_sigma = 0, threshold = 0;  // m
  std::size_t common_cells = 0, reference_only_cells = 0, inspection_only_cells = 0;
  std::string summary() const;  // one line for the operator, under 256 characters
};

// A vehicle model's surface as the check compares and stores it: one point per `spacing` cell,
// with its normal.
geometry::PointCloud sample_underside(const geometry::TriangleMesh& model, double spacing = 0.005);

// Both surfaces in their vehicle frames, with normals (the reference's are the ICP target's).
// Throws std::invalid_argument on bad options or a surface without normals.
CheckResult check_underside(const geometry::PointCloud& reference, const geometry::PointCloud& inspection,
                            const CheckOptions& options = {});

}  // namespace sfc::threat
