// range-mesh: range images in, triangle meshes out. Calibrates every pixel into the brick frame
// (the frame's per-profile poses, or the calibration file's constant motion), triangulates the
// organized grid rejecting depth jumps and grazing triangles, and adds vertex normals.
#include <sfc/geometry/organized_meshing.hpp>
#include <sfc/range/calibration.hpp>
#include <sfc/range/organized_points.hpp>

#include "sfc/plugin.hpp"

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
      : Module(host),
        calibration_(sfc::range::load_calibration_file(c.at("calibration").get<std::string>())),
        mesher_(options(c)) {}

  // Every buffer (the image, its points, the mesher's) lives on between frames: the brick sends
  // images of one size, so after the first nothing is allocated but the output frame, which the
  // mesh is written into directly.
  void process(uint32_t, const sfc::Frame& in) override {
    auto view = in.range_image();
    if (image_.width() != view.width() || image_.profiles() != view.height() ||
        image_.no_measurement() != view.no_measurement())
      image_ = sfc::range::RangeImage(view.width(), view.height(), view.no_measurement());
    std::copy(view.range().begin(), view.range().end(), image_.codes().begin());
    sfc::range::ProfilePoses poses;
    if (!view.profile_poses().empty()) {
      std::vector<Eigen::Isometry3d> per_profile;
      per_profile.reserve(view.profile_poses().size());
      for (const auto& p : view.profile_poses()) per_profile.push_back(to_isometry(p));
      poses = sfc::range::ProfilePoses::per_profile(std::move(per_profile));
    } else {
      auto motion = calibration_.motion.value_or(sfc::range::ConstantMotion{});
      poses = sfc::range::ProfilePoses::constant_speed(to_isometry(in.pose()), motion.speed, motion.profile_rate);
    }
    // One laser origin per profile: the grid's per-row origins.
    sfc::range::to_points(image_, calibration_.calibration, poses, grid_.points, grid_.valid, grid_.sensor_origins);
    grid_.width = static_cast<int>(view.width());
    grid_.height = static_cast<int>(view.height());
    // Meshed straight into the frame, with vertex normals.
    const auto counts = mesher_.triangulate(grid_);
    auto out = host().make_mesh(counts.vertices, counts.triangles, SFC_HAS_NORMALS);
    mesher_.write(out.positions(), out.normals(), out.indices());
    host().emit(0, std::move(out), in);
  }

 private:
  static sfc::geometry::OrganizedMeshOptions options(const nlohmann::json& c) {
    sfc::geometry::OrganizedMeshOptions o;
    o.max_edge_length = c.at("max_edge_length");
    o.min_edge_ray_angle_deg = c.at("min_edge_ray_angle_deg");
    o.max_view_angle_deg = c.at("max_view_angle_deg");
    o.keep_isolated_vertices = false;
    if (auto why = o.check(); !why.empty()) throw sfc::FatalError(why);
    return o;
  }

  sfc::range::CalibrationFile calibration_;
  sfc::geometry::OrganizedMesher mesher_;
  sfc::range::RangeImage image_;
  sfc::geometry::OrganizedGrid grid_;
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
