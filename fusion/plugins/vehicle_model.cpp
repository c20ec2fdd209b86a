// vehicle-model: range images in, one model of the vehicle per inspection out. Every image of an
// inspection is calibrated into the brick frame, registered onto the passes before it and fused
// into one surface (sfc::vehicle::InspectionModel); after each pass (a provisional model, when
// `progress` is on) and once the inspection ends, the surface is moved into the vehicle's frame,
// segmented once and fitted part by part (sfc::vehicle::build_vehicle_model).
//
// Passes and inspections come from the frames (ABI 1.2: inspection id, pass index, the
// SFC_ENDS_PASS / SFC_ENDS_INSPECTION marks the scanner sets). A source that marks nothing is
// delimited by its data: an image with less than `presence` of its pixels measured means no
// vehicle over the scanner, which ends the pass in progress. An inspection also ends when the next
// one begins and when the brick stops, so no inspection is ever left unreported.
#include <sfc/vehicle/inspection_model.hpp>
#include <sfc/vehicle/vehicle_model.hpp>

#include <chrono>
#include <optional>

#include "mesh_frames.hpp"
#include "range_frames.hpp"

namespace {

using Clock = std::chrono::steady_clock;

class VehicleModelPlugin : public sfc::Module {
 public:
  VehicleModelPlugin(sfc::Host& host, const nlohmann::json& c)
      : Module(host), gridder_(sfc::range::load_calibration_file(c.at("calibration").get<std::string>())) {
    inspection_options_.integration.voxel_size = c.at("voxel_size");
    inspection_options_.register_passes = c.at("register");
    inspection_options_.icp.max_correspondence_distance = c.at("max_registration_distance");
    model_options_.min_part_vertices = c.at("min_part_vertices");
    model_options_.fit.deformation =
        c.at("deform") == "auto" ? sfc::superquadric::Deformation::kAll : sfc::superquadric::Deformation::kNone;
    progress_ = c.at("progress");
    presence_ = c.at("presence");
    if (auto why = inspection_options_.check(); !why.empty()) throw sfc::FatalError(why);
    if (auto why = model_options_.check(); !why.empty()) throw sfc::FatalError(why);
  }

  void process(uint32_t, const sfc::Frame& in) override {
    const auto& grid = gridder_.grid(in);
    const bool marked = in.inspection_id() != 0;
    if (inspection_ && marked && in.inspection_id() != inspection_->id) finish(false);
    const double measured = static_cast<double>(grid.valid_count()) / static_cast<double>(std::max<std::size_t>(grid.size(), 1));
    if (!marked && measured < presence_) {  // no vehicle over the scanner: the pass in progress ended
      if (inspection_ && inspection_->pass_open) end_pass();
      return;
    }
    if (!inspection_) begin(in);
    auto& s = *inspection_;
    const uint32_t pass = marked ? in.pass_index() : s.unmarked_pass;
    if (s.pass_open && pass != s.pass) end_pass();
    s.pass = pass;
    s.pass_open = true;
    if (measured > 0) s.model.add_image(grid, pass);
    s.last_time_ns = in.timestamp_ns();
    if (in.ends_inspection()) finish(true);
    else if (in.ends_pass()) end_pass();
  }

  void stop() override {
    if (inspection_) finish(false);
  }

 private:
  struct Inspection {
    uint64_t id = 0;
    sfc::vehicle::InspectionModel model;
    uint32_t pass = 0, unmarked_pass = 0;
    bool pass_open = false;
    int64_t last_time_ns = 0;
  };

  void begin(const sfc::Frame& in) {
    // An unmarked source gets ids from the clock, like the simulator's default.
    const uint64_t id = in.inspection_id() != 0 ? in.inspection_id() : static_cast<uint64_t>(host().now_ns() / 1000000);
    inspection_.emplace(Inspection{id, sfc::vehicle::InspectionModel(inspection_options_)});
  }

  void end_pass() {
    auto& s = *inspection_;
    s.pass_open = false;
    ++s.unmarked_pass;
    if (progress_ && s.model.images() > 0) publish(s, /*provisional=*/true);
  }

  // `complete`: the source marked the inspection's end (otherwise a new one began, or the brick stops).
  void finish(bool complete) {
    auto& s = *inspection_;
    if (s.model.images() > 0) publish(s, false);
    if (!complete) host().info("inspection " + std::to_string(s.id) + " ended without its end mark");
    inspection_.reset();
  }

  void publish(const Inspection& s, bool provisional) {
    const auto t0 = Clock::now();
    auto model = sfc::vehicle::build_vehicle_model(s.model.extract(), s.model.travel_direction(), model_options_);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    const uint64_t id = ++models_;
    const uint32_t flags = provisional ? SFC_PROVISIONAL : (SFC_ENDS_PASS | SFC_ENDS_INSPECTION);
    const uint32_t last_pass = s.pass;

    auto mesh = sfc::fusion::make_mesh_frame(host(), model.mesh);
    stamp(mesh, s, id, last_pass, flags, model);
    host().emit(0, std::move(mesh));

    auto set = host().make_superquadric_set(static_cast<uint32_t>(model.parts.size()),
                                            SFC_HAS_PART_DETAILS | SFC_HAS_MODEL_SUMMARY);
    for (std::size_t i = 0; i < model.parts.size(); ++i) {
      const auto& part = model.parts[i];
      sfc_superquadric_part& p = set.parts()[i];
      p = {};
      p.label = part.label;
      p.point_count = static_cast<uint32_t>(part.point_count);
      const auto params = part.parameters.to_array();
      std::copy(params.begin(), params.end(), p.params);
      p.residual_mean = part.residual.mean;
      p.residual_median = part.residual.median;
      p.residual_p95 = part.residual.p95;
      p.inlier_fraction = part.inlier_fraction;
      p.iterations = static_cast<uint32_t>(part.iterations);
      p.primitive = part.primitive == sfc::vehicle::Primitive::kPlanarPatch ? SFC_PRIMITIVE_PLANAR_PATCH
                                                                            : SFC_PRIMITIVE_SUPERQUADRIC;
      set.details()[i] = {part.seen_fraction, part.area, part.prior_mask, 0};
    }
    sfc_model_summary& summary = *set.summary();
    summary.coverage = model.coverage;
    summary.registration_rms = s.model.registration_rms();
    summary.seen_area_m2 = model.seen_area;
    summary.passes = static_cast<uint32_t>(s.model.passes());
    summary.unexplained_points = static_cast<uint32_t>(model.unexplained_vertices);
    summary.vehicle_frame = sfc::fusion::to_pose(model.frame.vehicle_to_world);
    stamp(set, s, id, last_pass, flags, model);
    host().emit(1, std::move(set));

    host().info(std::string(provisional ? "provisional" : "final") + " model of inspection " + std::to_string(s.id) +
                ": " + std::to_string(s.model.passes()) + " passes, " + std::to_string(s.model.images()) + " images (" +
                std::to_string(s.model.images_registered()) + " registered, rms " +
                std::to_string(s.model.registration_rms() * 1000) + " mm), " + std::to_string(model.mesh.vertex_count()) +
                " vertices, " + std::to_string(model.parts.size()) + " parts, coverage " +
                std::to_string(model.coverage) + ", " + std::to_string(ms) + " ms");
  }

  static void stamp(sfc::OutFrame& out, const Inspection& s, uint64_t id, uint32_t pass, uint32_t flags,
                    const sfc::vehicle::VehicleModel& model) {
    out.set_frame_id(id);
    out.set_timestamp_ns(s.last_time_ns);
    out.set_pose(sfc::fusion::to_pose(model.frame.vehicle_to_world));
    out.set_inspection(s.id, pass, flags);
  }

  sfc::fusion::RangeGridder gridder_;
  sfc::vehicle::InspectionOptions inspection_options_;
  sfc::vehicle::VehicleModelOptions model_options_;
  bool progress_ = true;
  double presence_ = 0.02;
  std::optional<Inspection> inspection_;
  uint64_t models_ = 0;
};

constexpr sfc_port inputs[] = {{"images", SFC_FRAME_RANGE_IMAGE, "range images with per-profile poses, in inspections"}};
constexpr sfc_port outputs[] = {
    {"model", SFC_FRAME_LABELED_MESH, "the fused surface in the vehicle frame, a part label per vertex"},
    {"superquadrics", SFC_FRAME_SUPERQUADRIC_SET, "one primitive per part, with details and the model summary"}};

}  // namespace

SFC_PLUGIN(VehicleModelPlugin, "vehicle-model", "1.0.0",
           "registers and fuses an inspection's passes, then segments and fits the whole vehicle once",
           SFC_KIND_FUSION, inputs, outputs, R"json({
  "type": "object",
  "additionalProperties": false,
  "required": ["calibration"],
  "properties": {
    "calibration":       {"type": "string", "format": "path", "description": "sheet-of-light calibration YAML"},
    "voxel_size":        {"type": "number", "exclusiveMinimum": 0, "default": 0.003, "description": "metres, integration grid"},
    "register":          {"type": "boolean", "default": true, "description": "refine each image of a later pass by ICP onto the passes before it"},
    "max_registration_distance": {"type": "number", "exclusiveMinimum": 0, "default": 0.04, "description": "metres, ICP pairs farther apart are rejected"},
    "min_part_vertices": {"type": "integer", "minimum": 11, "default": 200, "description": "smaller parts are left unexplained"},
    "deform":            {"enum": ["auto", "none"], "default": "auto", "description": "auto: tapering and bending where they explain the points clearly better"},
    "progress":          {"type": "boolean", "default": true, "description": "a provisional model after each pass"},
    "presence":          {"type": "number", "minimum": 0, "maximum": 1, "default": 0.02, "description": "unmarked sources: below this share of measured pixels no vehicle is over the scanner"}
  }
})json");
