// sim-scanner: the simulated sheet-of-light scanner as a sensor. Plays a scene's passes profile
// by profile, at the scanner's rate or as fast as possible, emitting every profile and, every
// `profiles_per_image` profiles, a range image with its per-profile poses (the Ranger stacks
// 512 profiles into a 512x512 image). The scene's passes make one inspection: every frame
// carries the inspection id and its pass index, a pass's last image is marked SFC_ENDS_PASS and
// the scene's last SFC_ENDS_INSPECTION; with `loop`, each round of the scene is a new inspection,
// with the next seed's noise.
// The scene's ground truth stays in the scene file.
#include <sfc/range/calibration.hpp>
#include <sfc/sim/simulator.hpp>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "sfc/plugin.hpp"

namespace {

sfc_pose to_pose(const Eigen::Isometry3d& t) {
  Eigen::Quaterniond q(t.linear());
  return {{t.translation().x(), t.translation().y(), t.translation().z()}, {q.w(), q.x(), q.y(), q.z()}};
}

class SimScanner : public sfc::Module {
 public:
  SimScanner(sfc::Host& host, const nlohmann::json& c)
      : Module(host),
        simulator_(std::make_unique<sfc::sim::Simulator>(sfc::sim::load_scene(c.at("scene").get<std::string>()),
                                                         c.at("seed").get<uint64_t>())),
        passes_(c.at("passes")),
        per_image_(c.at("profiles_per_image")),
        realtime_(c.at("realtime")),
        loop_(c.at("loop")),
        nominal_(c.at("poses") == "nominal"),
        next_inspection_(c.at("first_inspection_id").get<uint64_t>()) {
    // Ids unique across runs unless the manifest fixes them: milliseconds since the epoch.
    if (next_inspection_ == 0) next_inspection_ = static_cast<uint64_t>(host.now_ns() / 1000000);
    if (passes_ == 0 || passes_ > simulator_->pass_count()) passes_ = simulator_->pass_count();
    if (c.contains("calibration")) check_calibration(c.at("calibration").get<std::string>());
    restart_stream();
  }

  void start() override { started_ = std::chrono::steady_clock::now(); }

  bool tick() override {
    if (!stream_->next(profile_)) {
      flush_image();
      if (!loop_) return false;
      restart_stream();
      return true;
    }
    if (realtime_) pace();
    const auto& g = simulator_->geometry().model();
    auto out = host().make_range_profile(static_cast<uint32_t>(profile_.codes.size()), static_cast<uint16_t>(g.bins),
                                         sfc::sim::Simulator::kNoMeasurement, static_cast<uint32_t>(profile_.index));
    std::copy(profile_.codes.begin(), profile_.codes.end(), out.range().begin());
    const auto& pose = nominal_ ? profile_.nominal_pose : profile_.pose;
    out.set_pose(to_pose(pose));
    out.set_frame_id(image_id());
    const bool last_of_pass = profile_.index + 1 == simulator_->profiles_per_pass();
    const bool last_of_inspection = last_of_pass && profile_.pass + 1 == passes_;
    const uint32_t flags = (last_of_pass ? SFC_ENDS_PASS : 0u) | (last_of_inspection ? SFC_ENDS_INSPECTION : 0u);
    out.set_inspection(inspection_id_, static_cast<uint32_t>(profile_.pass), flags);
    host().emit(0, std::move(out));

    if (profile_.pass != pass_ || image_codes_.empty()) begin_image();
    image_codes_.insert(image_codes_.end(), profile_.codes.begin(), profile_.codes.end());
    image_poses_.push_back(to_pose(pose));
    if (image_poses_.size() == per_image_ || last_of_pass) flush_image(flags);
    return true;
  }

 private:
  void check_calibration(const std::string& file) {
    auto shipped = sfc::range::load_calibration_file(file);
    if (!(shipped.calibration == simulator_->geometry().calibration()))
      throw sfc::FatalError("calibration '" + file +
                            "' does not match the scene's scanner model; regenerate it with `sfc scan SCENE -o DIR`");
  }

  void restart_stream() {
    // Each round is another inspection of the same vehicle: the same scene, fresh noise.
    if (cycle_ > 0) {
      sfc::sim::Scene scene = simulator_->scene();
      const uint64_t seed = simulator_->seed() + 1;
      stream_.reset();
      simulator_ = std::make_unique<sfc::sim::Simulator>(std::move(scene), seed);
    }
    stream_ = std::make_unique<sfc::sim::ProfileStream>(*simulator_, passes_);
    pass_ = SIZE_MAX;
    ++cycle_;
    inspection_id_ = next_inspection_++;
  }

  // Sleeps until the profile's acquisition time, in short steps so a stop is seen promptly.
  void pace() {
    auto due = started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(pass_offset_s() + profile_.timestamp));
    while (std::chrono::steady_clock::now() < due && !host().stop_requested())
      std::this_thread::sleep_until(std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
  }
  // Passes play one after the other: a pass starts when the previous one would have ended.
  double pass_offset_s() const {
    double profiles = static_cast<double>(simulator_->profiles_per_pass());
    double per_pass = profiles / profile_rate();
    return per_pass * static_cast<double>((cycle_ - 1) * passes_ + profile_.pass);
  }
  double profile_rate() const { return simulator_->scene().scanner.profile_rate; }

  uint64_t image_id() const { return images_emitted_ + 1; }

  void begin_image() {
    flush_image();
    pass_ = profile_.pass;
  }

  // flags: the inspection marks of the image's last profile.
  void flush_image(uint32_t flags = 0) {
    if (image_poses_.empty()) return;
    uint32_t width = static_cast<uint32_t>(image_codes_.size() / image_poses_.size());
    auto out = host().make_range_image(width, static_cast<uint32_t>(image_poses_.size()),
                                       static_cast<uint16_t>(simulator_->geometry().model().bins),
                                       sfc::sim::Simulator::kNoMeasurement, true);
    std::copy(image_codes_.begin(), image_codes_.end(), out.range().begin());
    std::copy(image_poses_.begin(), image_poses_.end(), out.profile_poses().begin());
    out.set_pose(image_poses_.front());
    out.set_frame_id(++images_emitted_);
    out.set_inspection(inspection_id_, static_cast<uint32_t>(pass_), flags);
    host().emit(1, std::move(out));
    image_codes_.clear();
    image_poses_.clear();
  }

  std::unique_ptr<sfc::sim::Simulator> simulator_;
  std::unique_ptr<sfc::sim::ProfileStream> stream_;
  size_t passes_;
  size_t per_image_;
  bool realtime_, loop_, nominal_;
  sfc::sim::SimulatedProfile profile_;
  size_t pass_ = SIZE_MAX;
  uint64_t cycle_ = 0, images_emitted_ = 0;
  uint64_t next_inspection_ = 0, inspection_id_ = 0;
  std::vector<uint16_t> image_codes_;
  std::vector<sfc_pose> image_poses_;
  std::chrono::steady_clock::time_point started_;
};

constexpr sfc_port outputs[] = {{"profiles", SFC_FRAME_RANGE_PROFILE, "every laser profile, with its pose"},
                                {"images", SFC_FRAME_RANGE_IMAGE, "profiles stacked into range images, with poses"}};

}  // namespace

SFC_PLUGIN(SimScanner, "sim-scanner", "1.1.0", "simulated sheet-of-light undercarriage scanner", SFC_KIND_SENSOR,
           sfc::no_ports, outputs, R"json({
  "type": "object",
  "additionalProperties": false,
  "required": ["scene"],
  "properties": {
    "scene":              {"type": "string", "format": "path", "description": "scene YAML (configs/scenes)"},
    "calibration":        {"type": "string", "format": "path", "description": "if set, checked against the scene's scanner"},
    "seed":               {"type": "integer", "minimum": 0, "default": 1, "description": "noise of the first round; each later round (loop) takes the next"},
    "passes":             {"type": "integer", "minimum": 0, "default": 1, "description": "0 = every pass in the scene"},
    "profiles_per_image": {"type": "integer", "minimum": 1, "maximum": 100000, "default": 512},
    "realtime":           {"type": "boolean", "default": true, "description": "pace at the scanner's profile rate"},
    "loop":               {"type": "boolean", "default": false, "description": "start over after the last pass"},
    "poses":              {"enum": ["true", "nominal"], "default": "true", "description": "true poses or the planned path (odometry)"},
    "first_inspection_id": {"type": "integer", "minimum": 0, "default": 0, "description": "id of the first inspection, then +1 per round of the scene; 0 = milliseconds since the epoch at start"}
  }
})json");
