// A vehicle's model from its inspection's fused surface: the surface moved into the vehicle frame,
// segmented once into parts, each part fitted once, whole (seed paper §2.2 on the integrated mesh).
//
// A part is one of two primitives, chosen by what its surface shows:
//  * a planar patch (floor pan, heat shields, panels) when nearly all of its surface lies within
//    `plane_tolerance` of one plane: a box superquadric (e1 = e2 = 0.1) whose lower face spans the
//    seen rectangle of that plane. Its thickness is not seen from one side and comes from the
//    prior (`sheet_thickness`), as the part's prior mask says. Coplanar patches (pieces of one
//    sheet that a part in front of it cut apart) are joined into one;
//  * a superquadric otherwise, fitted undeformed, then bent, tapered, and both; a deformed fit is
//    kept only when it explains the points clearly better (`deformation_gain`) with no taper at its
//    bound, and the choice is reported (`deformed`, the residuals of both, the prior mask).
// Each part states its residuals, its point count, its seen surface area and the share of its model
// surface the data cover; the model states its coverage of the undercarriage's footprint.
//
//   sfc::vehicle::VehicleModel model = sfc::vehicle::build_vehicle_model(inspection.extract(),
//                                                                       inspection.travel_direction());
//   for (const auto& part : model.parts) report(part);
#pragma once

#include "sfc/vehicle/vehicle_frame.hpp"

#include <sfc/geometry/part_segmentation.hpp>
#include <sfc/geometry/triangle_mesh.hpp>
#include <sfc/superquadric/fit.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sfc::vehicle {

enum class Primitive { kSuperquadric, kPlanarPatch };

struct VehicleModelOptions {
  geometry::PartSegmentationOptions segmentation = default_segmentation();
  superquadric::FitOptions fit = default_fit();
  std::size_t min_part_vertices = 200;  // smaller parts are left unexplained
  double plane_tolerance = 0.003;       // m: a planar patch has `plane_share` of its area this close
  double plane_share = 0.9;
  double coplanar_angle_deg = 5;        // patches this parallel and within 2 plane_tolerance: one sheet
  double sheet_thickness = 0.002;       // m, the prior thickness of a sheet seen from one side
  double deformation_gain = 0.2;        // the deformed fit must cut the mean residual by this share
  double coverage_cell = 0.02;          // m, the footprint grid of `coverage`
  double seen_tolerance = 0.006;        // m, a model surface sample is seen with data this close
  double explained_tolerance = 0.005;   // m, a vertex farther from its part's model is unexplained
  std::string check() const;

  // The fused surface is far less noisy than one scan, so parts stand out at a smaller saliency
  // (a heat shield 15 mm under the floor pan); and with the passes filling most occlusions, two
  // pieces of surface on one plane or one line are two parts, not one cut apart.
  static geometry::PartSegmentationOptions default_segmentation() {
    geometry::PartSegmentationOptions o;
    o.join_surface_pieces = false;
    o.watershed.merge_depth = 4;
    return o;
  }
  static superquadric::FitOptions default_fit() {
    superquadric::FitOptions o;
    o.statistics_points = 20000;
    o.deformation = superquadric::Deformation::kAll;  // tried, kept only where it earns its place
    return o;
  }
};

struct VehiclePart {
  int label = 0;
  Primitive primitive = Primitive::kSuperquadric;
  superquadric::Parameters parameters;  // vehicle frame
  superquadric::ResidualStatistics residual;  // point-to-model distances of the part's vertices
  double inlier_fraction = 0;   // vertices within explained_tolerance of the model
  std::size_t point_count = 0;
  int iterations = 0;
  bool deformed = false;        // tapering/bending kept by model selection
  double undeformed_mean = 0;   // the evidence: mean residuals of both fits (superquadrics only)
  double deformed_mean = 0;     // the best deformed fit's, kept or not; 0 when none was tried
  double seen_fraction = 0;     // share of the model's surface with data within seen_tolerance
  double area = 0;              // m^2 of the part's measured surface
  std::uint32_t prior_mask = 0; // bit i: parameter i (Parameters::to_array order) is the prior's
};

struct VehicleModel {
  VehicleFrame frame;
  geometry::TriangleMesh mesh;     // vehicle frame, vertex and face labels (-1: no part)
  std::vector<VehiclePart> parts;  // ascending label
  double coverage = 0;             // seen share of the footprint (cells inside the seen outline)
  double seen_area = 0;            // m^2
  std::size_t unexplained_vertices = 0;  // no part, or beyond explained_tolerance of their part
  double segmentation_ms = 0, fitting_ms = 0;
};

// Distance from a point (vehicle frame) to a part's model surface: Euclidean for a planar patch
// (its box), the radial distance of eq. 6 for a superquadric (what its fit minimised). The radial
// distance of a flat box is no distance at all: a point a centimetre under a metre-wide sheet
// lies half a metre from it along the ray from its centre.
double surface_distance(const VehiclePart& part, const Eigen::Vector3d& point);

// `surface` in the brick frame (z up, normals towards the scanner); `travel` the robot's
// direction. Throws std::invalid_argument on bad options.
VehicleModel build_vehicle_model(geometry::TriangleMesh surface, const Eigen::Vector3d& travel,
                                 const VehicleModelOptions& options = {});

}  // namespace sfc::vehicle
