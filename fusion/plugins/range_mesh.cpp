// range-mesh: range images in, triangle meshes out. Calibrates every pixel into the brick frame
// (the frame's per-profile poses, or the calibration file's constant motion), triangulates the
// organized grid rejecting depth jumps and grazing triangles, and adds vertex normals.
#include <sfc/geometry/normals.hpp>
#include <sfc/geometry/organized_meshing.hpp>
#include <sfc/range/calibration.hpp>
#include <sfc/range/organized_points.hpp>

#include "mesh_frames.hpp"

namespace {

Eigen::Isometry3d to_isometry(const sfc_pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.orientation[0], p.orientation[1], p.orientation[2], p.orientation[3])
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position[0], p.position[1], p.position[2]);
  return t;
}

class RangeMesh : public sfc::Module {
 public:
  RangeMesh(sfc::Host& host, const nlohmann::json& c)
      : Module(host), calibration_(sfc::range::load_calibration_file(c.at("calibration").get<std::string>())) {
    options_.max_edge_length = c.at("max_edge_length");
    options_.min_edge_ray_angle_deg = c.at("min_edge_ray_angle_deg");
    options_.max_view_angle_deg = c.at("max_view_angle_deg");
    options_.keep_isolated_vertices = false;
    if (auto why = options_.check(); !why.empty()) throw sfc::FatalError(why);
  }

  void process(uint32_t, const sfc::Frame& in) override {
    auto view = in.range_image();
    sfc::range::RangeImage image(view.width(), view.height(), view.no_measurement());
    std::copy(view.range().begin(), view.range().end(), image.codes().begin());
    sfc::range::ProfilePoses poses;
    if (!view.profile_poses().empty()) {
      std::vector<Eigen::Isometry3d> per_profile;
      for (const auto& p : view.profile_poses()) per_profile.push_back(to_isometry(p));
      poses = sfc::range::ProfilePoses::per_profile(std::move(per_profile));
    } else {
      auto motion = calibration_.motion.value_or(sfc::range::ConstantMotion{});
      poses = sfc::range::ProfilePoses::constant_speed(to_isometry(in.pose()), motion.speed, motion.profile_rate);
    }
    auto points = sfc::range::to_points(image, calibration_.calibration, poses);
    sfc::geometry::OrganizedGrid grid(static_cast<int>(points.width), static_cast<int>(points.height));
    grid.points = std::move(points.points);
    grid.valid = std::move(points.valid);
    grid.sensor_origins = std::move(points.origins);
    auto mesh = sfc::geometry::mesh_organized_grid(grid, options_);
    sfc::geometry::compute_vertex_normals(mesh);
    host().emit(0, sfc::fusion::make_mesh_frame(host(), mesh), in);
  }

 private:
  sfc::range::CalibrationFile calibration_;
  sfc::geometry::OrganizedMeshOptions options_;
};

constexpr sfc_port inputs[] = {{"images", SFC_FRAME_RANGE_IMAGE, "range images, per-profile poses if known"}};
constexpr sfc_port outputs[] = {{"mesh", SFC_FRAME_MESH, "triangle mesh with vertex normals, brick frame"}};

}  // namespace

SFC_PLUGIN(RangeMesh, "range-mesh", "1.0.0", "calibrates range images and triangulates them into meshes",
           SFC_KIND_FUSION, inputs, outputs, R"json({
  "type": "object",
  "additionalProperties": false,
  "required": ["calibration"],
  "properties": {
    "calibration":            {"type": "string", "format": "path", "description": "sheet-of-light calibration YAML"},
    "max_edge_length":        {"type": "number", "minimum": 0, "default": 0, "description": "metres; 0 = no limit"},
    "min_edge_ray_angle_deg": {"type": "number", "minimum": 0, "maximum": 90, "default": 8, "description": "depth-jump test"},
    "max_view_angle_deg":     {"type": "number", "minimum": 0, "maximum": 90, "default": 87, "description": "grazing test"}
  }
})json");
