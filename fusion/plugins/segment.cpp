// segment: meshes in, labeled meshes out. Fast Marching Watersheds (seed paper eqs. 1-2) at the
// scale of the parts: vertices clustered into cells, principal curvatures and watersheds on the
// cells, one label per visual part on every vertex (sfc::geometry::segment_parts).
#include <sfc/geometry/part_segmentation.hpp>

#include "mesh_frames.hpp"

namespace {

class Segment : public sfc::Module {
 public:
  Segment(sfc::Host& host, const nlohmann::json& c) : Module(host) {
    options_.cell_size = c.at("cell_size");
    options_.cell_factor = c.at("cell_factor");
    options_.curvature.rings = c.at("rings");
    options_.watershed.levels = c.at("levels");
    options_.watershed.noise_span = c.at("noise_span");
    options_.watershed.noise_below = c.at("noise_below");
    options_.watershed.merge_depth = c.at("merge_depth");
    options_.watershed.min_region_fraction = c.at("min_region_fraction");
    options_.watershed.min_region_vertices = c.at("min_region_vertices");
    options_.region_statistics = false;  // the parts frame carries labels only
    if (auto why = options_.check(); !why.empty()) throw sfc::FatalError(why);
  }

  // The input frame is read in place and copied once, into the output with the labels.
  void process(uint32_t, const sfc::Frame& in) override {
    const auto view = in.mesh();
    const auto segmentation = sfc::geometry::segment_parts(sfc::fusion::mesh_arrays(view), options_);
    host().debug("segmented " + std::to_string(view.vertex_count()) + " vertices (" +
                 std::to_string(segmentation.coarse_vertices) + " cells) into " +
                 std::to_string(segmentation.regions.size()) + " regions");
    host().emit(0, sfc::fusion::make_labeled_mesh_frame(host(), view, segmentation.vertex_labels, segmentation.face_labels),
                in);
  }

 private:
  sfc::geometry::PartSegmentationOptions options_;
};

constexpr sfc_port inputs[] = {{"mesh", SFC_FRAME_MESH, "triangle mesh with normals"}};
constexpr sfc_port outputs[] = {{"parts", SFC_FRAME_LABELED_MESH, "the mesh with a part label per vertex and face"}};

}  // namespace

// Defaults are sfc::geometry::PartSegmentationOptions' (tuned on the simulator's scenes; see
// docs/geometry.md).
SFC_PLUGIN(Segment, "segment", "1.1.0", "Fast Marching Watershed segmentation of meshes into parts", SFC_KIND_FUSION,
           inputs, outputs, R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "cell_size":           {"type": "number", "minimum": 0, "default": 0, "description": "metres; vertices are clustered into cells of this size (0: cell_factor median edge lengths)"},
    "cell_factor":         {"type": "number", "exclusiveMinimum": 0, "default": 4, "description": "cell size in median edge lengths when cell_size is 0"},
    "rings":               {"type": "integer", "minimum": 1, "maximum": 4, "default": 2, "description": "curvature neighbourhood, in rings of cells"},
    "levels":              {"type": "integer", "minimum": 2, "maximum": 1024, "default": 16, "description": "L of eq. (2)"},
    "noise_span":          {"type": "number", "minimum": 0, "default": 20, "description": "eq. (2) range above the median height, in robust standard deviations (0: 1 % quantiles)"},
    "noise_below":         {"type": "number", "minimum": 0, "default": 4, "description": "eq. (2) range below the median height, in robust standard deviations (0: noise_span)"},
    "merge_depth":         {"type": "integer", "minimum": 0, "default": 8, "description": "merge regions shallower than this, in levels"},
    "min_region_fraction": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.005},
    "min_region_vertices": {"type": "integer", "minimum": 1, "default": 10}
  }
})json");
