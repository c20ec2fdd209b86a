// segment: meshes in, labeled meshes out. Principal curvatures per vertex, then Fast Marching
// Watersheds on the directional height (seed paper eqs. 1-2): one label per visual part.
#include <sfc/geometry/curvature.hpp>
#include <sfc/geometry/watershed_segmentation.hpp>

#include "mesh_frames.hpp"

namespace {

class Segment : public sfc::Module {
 public:
  Segment(sfc::Host& host, const nlohmann::json& c) : Module(host) {
    options_.levels = c.at("levels");
    options_.merge_depth = c.at("merge_depth");
    options_.min_region_fraction = c.at("min_region_fraction");
    options_.min_region_vertices = c.at("min_region_vertices");
    if (auto why = options_.check(); !why.empty()) throw sfc::FatalError(why);
  }

  void process(uint32_t, const sfc::Frame& in) override {
    auto mesh = sfc::fusion::to_mesh(in.mesh());
    auto curvature = sfc::geometry::compute_curvature(mesh);
    auto segmentation = sfc::geometry::segment_watersheds(mesh, curvature, options_);
    mesh.vertex_labels = std::move(segmentation.vertex_labels);
    mesh.face_labels = std::move(segmentation.face_labels);
    host().debug("segmented " + std::to_string(mesh.vertex_count()) + " vertices into " +
                 std::to_string(segmentation.regions.size()) + " regions");
    host().emit(0, sfc::fusion::make_mesh_frame(host(), mesh), in);
  }

 private:
  sfc::geometry::WatershedOptions options_;
};

constexpr sfc_port inputs[] = {{"mesh", SFC_FRAME_MESH, "triangle mesh with normals"}};
constexpr sfc_port outputs[] = {{"parts", SFC_FRAME_LABELED_MESH, "the mesh with a part label per vertex and face"}};

}  // namespace

SFC_PLUGIN(Segment, "segment", "1.0.0", "Fast Marching Watershed segmentation of meshes into parts", SFC_KIND_FUSION,
           inputs, outputs, R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "levels":              {"type": "integer", "minimum": 2, "maximum": 1024, "default": 16, "description": "L of eq. (2)"},
    "merge_depth":         {"type": "integer", "minimum": 0, "default": 2, "description": "merge regions shallower than this, in levels"},
    "min_region_fraction": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.005},
    "min_region_vertices": {"type": "integer", "minimum": 1, "default": 10}
  }
})json");
