// range-mesh: range images in, triangle meshes out. Calibrates every pixel into the brick frame
// (the frame's per-profile poses, or the calibration file's constant motion), triangulates the
// organized grid rejecting depth jumps and grazing triangles, and adds vertex normals.
#include <sfc/geometry/organized_meshing.hpp>

#include "range_frames.hpp"

namespace {

class RangeMesh : public sfc::Module {
 public:
  RangeMesh(sfc::Host& host, const nlohmann::json& c)
      : Module(host),
        gridder_(sfc::range::load_calibration_file(c.at("calibration").get<std::string>())),
        mesher_(options(c)) {}

  // Every buffer (the image, its points, the mesher's) lives on between frames: the brick sends
  // images of one size, so after the first nothing is allocated but the output frame, which the
  // mesh is written into directly. The grid stays valid until write() has read it.
  void process(uint32_t, const sfc::Frame& in) override {
    const auto& grid = gridder_.grid(in);
    // Meshed straight into the frame, with vertex normals.
    const auto counts = mesher_.triangulate(grid);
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

  sfc::fusion::RangeGridder gridder_;
  sfc::geometry::OrganizedMesher mesher_;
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
