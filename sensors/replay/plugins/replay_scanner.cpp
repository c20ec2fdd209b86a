// replay-scanner: recorded scans played as a live sensor. Emits frames exactly like sim-scanner
// (every profile with its pose and the frame id of the image it goes into; every
// `profiles_per_image` profiles, or at the end of a pass, a range image with its per-profile
// poses), so range-mesh and everything after it cannot tell a replay from the scanner. Organized
// PLY scans have 3D points but no range codes: each becomes one point cloud on `points`. A
// play-through is one inspection and each recording (a scan's pass) one of its passes: frames
// carry the inspection id and pass index, and a recording's last profile and image are marked
// SFC_ENDS_PASS (the last recording's SFC_ENDS_INSPECTION).
// Every file is read and checked in start(): a corrupt or truncated one fails the module there
// (FatalError naming the file), before a frame is emitted.
#include <sfc/range/input_error.hpp>
#include <sfc/replay/pacer.hpp>
#include <sfc/replay/player.hpp>
#include <sfc/replay/recording.hpp>

#include <memory>
#include <optional>

#include "sfc/plugin.hpp"

namespace {

sfc_pose to_pose(const sfc::replay::ProfilePose& p) {
  return {{p.position[0], p.position[1], p.position[2]},
          {p.orientation[0], p.orientation[1], p.orientation[2], p.orientation[3]}};
}

class ReplayScanner : public sfc::Module {
 public:
  ReplayScanner(sfc::Host& host, const nlohmann::json& c)
      : Module(host), path_(c.at("path").get<std::string>()) {
    if (c.contains("calibration")) load_.calibration = c.at("calibration").get<std::string>();
    load_.nominal_poses = c.at("poses") == "nominal";
    if (c.contains("rate")) rate_ = c.at("rate").get<double>();
    play_.plays = c.at("loop").get<bool>() ? 0 : c.at("plays").get<uint64_t>();
    play_.start = c.at("start").get<size_t>();
    play_.limit = c.at("profiles").get<size_t>();
    play_.profiles_per_image = c.at("profiles_per_image").get<size_t>();
  }

  void start() override {
    try {
      loaded_ = sfc::replay::load_recordings(path_, load_);
    } catch (const sfc::range::InputError& e) {
      throw sfc::FatalError(std::string("cannot replay: ") + e.what());
    }
    try {
      player_ = std::make_unique<sfc::replay::Player>(loaded_.recordings, play_);
    } catch (const std::invalid_argument& e) {
      throw sfc::FatalError(path_ + ": " + e.what());
    }
    for (const auto& s : loaded_.skipped) host().info("skipping " + s.string() + ": not a recording");
    std::string names;
    for (const auto& r : loaded_.recordings) names += (names.empty() ? "" : ", ") + r.name;
    host().info("replaying " + std::to_string(loaded_.recordings.size()) + " recording(s) from " + path_ + " (" + names +
                "): " + std::to_string(player_->units_per_play()) + " profiles per play-through, " +
                (play_.plays == 0 ? std::string("looping") : std::to_string(play_.plays) + " play-through(s)") + ", " +
                (rate_ ? (*rate_ > 0 ? std::to_string(*rate_) + " profiles/s" : std::string("as fast as possible"))
                       : std::string("at the recorded rate")));
    pacer_.restart();
    image_codes_.clear();
    image_poses_.clear();
  }

  bool tick() override {
    sfc::replay::PlayedUnit u;
    if (!player_->next(u)) {
      host().info("end of stream: " + std::to_string(profiles_) + " profiles, " + std::to_string(images_) +
                  " range images, " + std::to_string(clouds_) + " point clouds");
      return false;
    }
    const auto& r = loaded_.recordings[u.recording];
    const double rate = rate_ ? *rate_ : r.profile_rate;
    if (!pacer_.wait(rate, [this] { return host().stop_requested(); })) return true;
    if (r.kind == sfc::replay::Recording::Kind::points) {
      emit_points(r, u.frame_id);
      return true;
    }
    // A play-through of the recordings is one inspection, each recording one of its passes.
    if (u.recording < last_recording_ || (u.recording == last_recording_ && u.index < last_index_) || inspection_id_ == 0)
      inspection_id_ = inspection_id_ == 0 ? static_cast<uint64_t>(host().now_ns() / 1000000) : inspection_id_ + 1;
    last_recording_ = u.recording;
    last_index_ = u.index;
    const bool ends_pass = u.index + 1 == r.image.profiles();
    const uint32_t marks = (ends_pass ? uint32_t{SFC_ENDS_PASS} : 0u) |
                           (ends_pass && u.recording + 1 == loaded_.recordings.size() ? uint32_t{SFC_ENDS_INSPECTION} : 0u);
    const auto codes = r.image.profile(u.index);
    auto out = host().make_range_profile(static_cast<uint32_t>(codes.size()), r.bins, r.image.no_measurement(),
                                         static_cast<uint32_t>(u.index));
    std::copy(codes.begin(), codes.end(), out.range().begin());
    if (!r.poses.empty()) out.set_pose(to_pose(r.poses[u.index]));
    out.set_frame_id(u.frame_id);
    out.set_inspection(inspection_id_, static_cast<uint32_t>(u.recording), marks);
    host().emit(0, std::move(out));
    ++profiles_;

    image_codes_.insert(image_codes_.end(), codes.begin(), codes.end());
    if (!r.poses.empty()) image_poses_.push_back(to_pose(r.poses[u.index]));
    if (u.last_in_image) flush_image(r, u.frame_id, static_cast<uint32_t>(u.recording), marks);
    return true;
  }

 private:
  void flush_image(const sfc::replay::Recording& r, uint64_t frame_id, uint32_t pass, uint32_t marks) {
    const auto width = static_cast<uint32_t>(r.image.width());
    const auto height = static_cast<uint32_t>(image_codes_.size() / width);
    const bool poses = !image_poses_.empty();
    auto out = host().make_range_image(width, height, r.bins, r.image.no_measurement(), poses);
    std::copy(image_codes_.begin(), image_codes_.end(), out.range().begin());
    if (poses) {
      std::copy(image_poses_.begin(), image_poses_.end(), out.profile_poses().begin());
      out.set_pose(image_poses_.front());
    }
    out.set_frame_id(frame_id);
    out.set_inspection(inspection_id_, pass, marks);
    host().emit(1, std::move(out));
    ++images_;
    image_codes_.clear();
    image_poses_.clear();
  }

  void emit_points(const sfc::replay::Recording& r, uint64_t frame_id) {
    const auto& g = r.points;
    auto out = host().make_point_cloud(g.valid_count());
    auto xyz = out.positions();
    size_t k = 0;
    for (size_t i = 0; i < g.points.size(); ++i) {
      if (!g.valid[i]) continue;
      for (int c = 0; c < 3; ++c) xyz[3 * k + c] = g.points[i][c];
      ++k;
    }
    out.set_frame_id(frame_id);
    host().emit(2, std::move(out));
    ++clouds_;
  }

  std::string path_;
  sfc::replay::LoadOptions load_;
  sfc::replay::PlayOptions play_;
  std::optional<double> rate_;
  sfc::replay::Loaded loaded_;
  std::unique_ptr<sfc::replay::Player> player_;
  sfc::replay::Pacer pacer_;
  std::vector<uint16_t> image_codes_;
  std::vector<sfc_pose> image_poses_;
  uint64_t profiles_ = 0, images_ = 0, clouds_ = 0;
  uint64_t inspection_id_ = 0;
  size_t last_recording_ = 0, last_index_ = 0;
};

constexpr sfc_port outputs[] = {
    {"profiles", SFC_FRAME_RANGE_PROFILE, "every recorded profile, with its pose"},
    {"images", SFC_FRAME_RANGE_IMAGE, "profiles stacked into range images, with poses"},
    {"points", SFC_FRAME_POINT_CLOUD, "organized PLY scans: the measured points of each, one cloud per scan"}};

}  // namespace

SFC_PLUGIN(ReplayScanner, "replay-scanner", "1.1.0", "plays recorded range scans as a live scanner", SFC_KIND_SENSOR,
           sfc::no_ports, outputs, R"json({
  "type": "object",
  "additionalProperties": false,
  "required": ["path"],
  "properties": {
    "path":               {"type": "string", "format": "path", "minLength": 1, "description": "scan directory, scan.yaml, .pgm/.png, organized .ply, or a directory of them"},
    "calibration":        {"type": "string", "format": "path", "description": "calibration YAML for PGM/PNG images"},
    "rate":               {"type": "number", "minimum": 0, "description": "profiles/s, 0 = as fast as possible; absent = the recording's own rate"},
    "loop":               {"type": "boolean", "default": false, "description": "start over after the end, forever"},
    "plays":              {"type": "integer", "minimum": 1, "default": 1, "description": "play-throughs when loop is false"},
    "start":              {"type": "integer", "minimum": 0, "default": 0, "description": "profiles skipped at the start of every play-through"},
    "profiles":           {"type": "integer", "minimum": 0, "default": 0, "description": "profiles per play-through, 0 = to the end"},
    "profiles_per_image": {"type": "integer", "minimum": 0, "maximum": 100000, "default": 512, "description": "0 = one image per pass"},
    "poses":              {"enum": ["recorded", "nominal"], "default": "recorded", "description": "scan directories: recorded poses or the planned path (odometry)"}
  }
})json");
