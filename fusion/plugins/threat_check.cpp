// threat-check: each final vehicle model (vehicle-model's `model`) against the vehicle's reference.
// The model's surface, evenly sampled, is registered onto the reference's and compared as the
// scanner sees it (sfc::threat::check_underside): something added is an ALARM, something missing
// or a registration that failed a WARNING, a clean inspection an INFO; each alarm frame names the
// vehicle and carries the inspection, the largest finding's location in the brick frame and its
// size. A vehicle without a reference gets one recorded from its first inspection (`record:
// first`, the default, which the INFO frame says), or a WARNING (`record: never`: a checkpoint
// whose references are curated). Provisional models are not checked: only a whole inspection is.
#include <sfc/threat/check.hpp>
#include <sfc/threat/reference_store.hpp>

#include <cstdio>

#include "mesh_frames.hpp"
#include "poses.hpp"

namespace {

class ThreatCheck : public sfc::Module {
 public:
  ThreatCheck(sfc::Host& host, const nlohmann::json& c)
      : Module(host),
        store_(references(host, c.at("references").get<std::string>())),
        vehicle_id_(c.at("vehicle_id").get<std::string>()),
        record_first_(c.at("record") == "first"),
        spacing_(c.at("surface_spacing").get<double>()) {
    if (auto why = sfc::threat::ReferenceStore::check_vehicle_id(vehicle_id_); !why.empty()) throw sfc::FatalError(why);
    options_.noise_sigmas = c.at("noise_sigmas");
    options_.min_threshold = c.at("min_threshold");
    options_.min_volume_m3 = c.at("min_volume_l").get<double>() * 1e-3;
    if (auto why = options_.check(); !why.empty()) throw sfc::FatalError(why);
  }

  void process(uint32_t, const sfc::Frame& in) override {
    if (in.inspection_flags() & SFC_PROVISIONAL) return;
    const auto surface = sfc::threat::sample_underside(sfc::fusion::to_mesh(in.mesh()), spacing_);
    std::optional<sfc::threat::Reference> reference;
    try {
      reference = store_.load(vehicle_id_);
    } catch (const sfc::threat::ReferenceError& e) {
      return emit(in, SFC_ALARM_WARNING, 0, {0, 0, 0}, std::string("threat check not run: ") + e.what());
    }
    if (!reference) {
      if (!record_first_)
        return emit(in, SFC_ALARM_WARNING, 0, {0, 0, 0},
                    "threat check not run: no reference of " + vehicle_id_ + " in " + store_.directory().string());
      store_.save({vehicle_id_, in.inspection_id(), in.timestamp_ns(), in.pass_index() + 1, 0.0, surface});
      return emit(in, SFC_ALARM_INFO, 0, {0, 0, 0},
                  "reference of " + vehicle_id_ + " recorded from inspection " + std::to_string(in.inspection_id()) +
                      " (" + std::to_string(surface.size()) + " points); later inspections are checked against it");
    }
    const auto result = sfc::threat::check_underside(reference->surface, surface, options_);
    Eigen::Vector3d where = Eigen::Vector3d::Zero();
    double value = 0;
    if (!result.findings.empty()) {
      const auto& f = result.findings.front();
      // Reference vehicle frame -> this inspection's vehicle frame -> the brick's.
      const Eigen::Vector3d in_inspection = result.registration.inverse().topLeftCorner<3, 4>() * f.centre.homogeneous();
      where = sfc::fusion::to_isometry(in.pose()) * in_inspection;
      value = f.size.maxCoeff();
    }
    emit(in, static_cast<sfc_alarm_level>(result.level), value, where, vehicle_id_ + ": " + result.summary());
  }

 private:
  static std::filesystem::path references(const sfc::Host& host, const std::string& configured) {
    if (!configured.empty()) return configured;
    try {
      return sfc::default_state_directory(host.brick_id(), "references");
    } catch (const std::runtime_error& e) {
      throw sfc::FatalError(std::string(e.what()) + ", or the threat-check config 'references'");
    }
  }

  void emit(const sfc::Frame& in, sfc_alarm_level level, double value, const Eigen::Vector3d& where,
            const std::string& message) {
    auto alarm = host().make_alarm("threat", level, value, "m", message.substr(0, 255));
    alarm.derive_from(in);
    alarm.location() = {{where.x(), where.y(), where.z()}, {1, 0, 0, 0}};
    host().emit(0, std::move(alarm));
  }

  sfc::threat::ReferenceStore store_;
  std::string vehicle_id_;
  bool record_first_;
  double spacing_;
  sfc::threat::CheckOptions options_;
};

constexpr sfc_port inputs[] = {{"model", SFC_FRAME_LABELED_MESH, "vehicle models (vehicle-model); provisional ones are skipped"}};
constexpr sfc_port outputs[] = {{"alarms", SFC_FRAME_ALARM, "kind threat: one frame per inspection (info when clean)"}};

}  // namespace

SFC_PLUGIN(ThreatCheck, "threat-check", "1.0.0", "compares each inspected vehicle with its reference: added or missing geometry",
           SFC_KIND_FUSION, inputs, outputs, R"json({
  "type": "object",
  "additionalProperties": false,
  "required": ["vehicle_id"],
  "properties": {
    "references":      {"type": "string", "format": "path", "default": "", "description": "directory of references, one folder per vehicle id; empty: $STATE_DIRECTORY/references, else $XDG_STATE_HOME/sfc/BRICK/references, else ~/.local/state/sfc/BRICK/references"},
    "vehicle_id":      {"type": "string", "minLength": 1, "description": "the vehicle inspected (letters, digits, '.', '_', '-')"},
    "record":          {"enum": ["first", "never"], "default": "first", "description": "first: a vehicle without a reference gets its first inspection recorded as one"},
    "surface_spacing": {"type": "number", "exclusiveMinimum": 0, "default": 0.005, "description": "metres between the surface points compared and stored"},
    "noise_sigmas":    {"type": "number", "exclusiveMinimum": 0, "default": 6, "description": "threshold in robust standard deviations of the height differences"},
    "min_threshold":   {"type": "number", "exclusiveMinimum": 0, "default": 0.008, "description": "metres: the threshold never drops below this"},
    "min_volume_l":    {"type": "number", "minimum": 0, "default": 0.02, "description": "litres: smaller findings are dropped"}
  }
})json");
