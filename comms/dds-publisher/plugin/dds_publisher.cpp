// dds-publisher: the brick's uplink as a comms plugin. Superquadric sets become compact reports
// (quantized parameters, residuals, the inspection and the model's quality, Draco points that no
// part explains), alarm and health frames become their DDS samples, meshes become geometry blobs;
// each goes to the partitions its route names, through the disk spool (sfc::uplink does the work;
// this file maps frames onto it).
#include <deque>

#include "sfc/idl/validation.hpp"
#include "sfc/plugin.hpp"
#include "sfc/spool/spool.hpp"
#include "sfc/uplink/report_builder.hpp"
#include "sfc/uplink/uplink.hpp"

namespace {

enum Input : uint32_t { kReports, kParts, kAlarms, kHealth, kGeometry };

class DdsPublisher : public sfc::Module {
 public:
  DdsPublisher(sfc::Host& host, const nlohmann::json& config) : Module(host) {
    try {
      options_ = sfc::uplink::UplinkOptions::from_json(config, std::string(host.brick_id()));
    } catch (const std::exception& e) {
      throw sfc::FatalError(e.what());
    }
  }

  void start() override {
    try {
      uplink_ = std::make_unique<sfc::uplink::Uplink>(options_, [this](sfc::uplink::LogLevel level, const std::string& m) {
        switch (level) {
          case sfc::uplink::LogLevel::debug: host().debug(m); break;
          case sfc::uplink::LogLevel::info: host().info(m); break;
          case sfc::uplink::LogLevel::warn: host().warn(m); break;
          case sfc::uplink::LogLevel::error: host().error(m); break;
        }
      });
    } catch (const sfc::spool::SpoolError& e) {
      throw sfc::FatalError(std::string("spool: ") + e.what());
    } catch (const std::invalid_argument& e) {
      throw sfc::FatalError(e.what());
    }
  }

  void process(uint32_t input, const sfc::Frame& in) override {
    try {
      switch (input) {
        case kReports: take_report(in); break;
        case kParts: remember_parts(in); break;
        case kAlarms: uplink_->publish(sfc::uplink::build_alarm(origin(in), in.alarm().raw())); break;
        case kHealth: uplink_->publish(sfc::uplink::build_health(origin(in), modules(in))); break;
        case kGeometry: publish_geometry(in); break;
        default: break;
      }
    } catch (const sfc::idl::MalformedSample& e) {
      // A frame that makes an invalid sample is dropped; what the brick already accepted is not.
      host().error(std::string("not published: ") + e.what());
    } catch (const std::invalid_argument& e) {
      // The same for a frame the report cannot be built from (a non-finite parameter, a negative
      // label): one bad scan must not restart the uplink.
      host().error(std::string("frame from '") + std::string(in.source()) + "' not published: " + e.what());
    } catch (const sfc::spool::SpoolError& e) {
      host().error(std::string("written to DDS but not stored in the spool: ") + e.what());
    }
    uplink_->service();
  }

  void stop() override {
    if (!uplink_) return;
    try {
      flush_pending();
    } catch (const std::exception& e) {   // as in process(): the set is dropped, the uplink closes cleanly
      host().error(std::string("not published: ") + e.what());
    }
    uplink_->flush(options_.ack_timeout);
    const auto s = uplink_->status();
    host().info("uplink closed: " + std::to_string(s.written) + " samples written, " + std::to_string(s.replayed) +
                " replayed, " + std::to_string(s.acknowledged) + " acknowledged, " +
                std::to_string(s.pending_reports) + " report(s) and " + std::to_string(s.pending_alarms) +
                " alarm(s) kept in the spool for the next start");
    uplink_.reset();
  }

 private:
  static sfc::uplink::FrameOrigin origin(const sfc::Frame& f) {
    return {std::string(f.brick_id()), f.frame_id(), f.timestamp_ns(), f.pose(),
            f.inspection_id(), f.pass_index(), f.inspection_flags()};
  }
  static std::span<const sfc_module_health> modules(const sfc::Frame& f) { return f.health().modules(); }

  // A report waits for the labeled mesh it was fitted to (same frame id) when one is expected: the
  // parts input has delivered meshes before, or the set describes a whole model (vehicle-model
  // emits its mesh beside it). The two come on different inputs, which the host serves in turn,
  // so the set may be taken first. It goes out without unexplained points once a later mesh or
  // report shows its mesh is not coming, or at stop.
  void take_report(const sfc::Frame& in) {
    flush_pending();
    if (find_mesh(in.frame_id()) || (recent_parts_.empty() && !in.superquadric_set().summary())) {
      publish_report(in);
      return;
    }
    host().debug("the set of scan " + std::to_string(in.frame_id()) + " waits for its mesh");
    pending_ = in;
  }

  // Taken out before it is published: a set that cannot be published is dropped once, not retried
  // on every later frame.
  void flush_pending() {
    if (!pending_) return;
    const sfc::Frame set = pending_;
    pending_ = {};
    publish_report(set);
  }

  const sfc::Frame* find_mesh(uint64_t frame_id) const {
    for (const auto& m : recent_parts_)
      if (m.frame_id() == frame_id) return &m;
    return nullptr;
  }

  void publish_report(const sfc::Frame& in) {
    const auto set = in.superquadric_set();
    const auto parts = set.parts();
    sfc::uplink::UnexplainedPoints unexplained;
    // The labeled mesh the parts were fitted to, when it is wired: its vertices no part took.
    if (const sfc::Frame* mesh_frame = find_mesh(in.frame_id())) {
      auto mesh = mesh_frame->mesh();
      unexplained = sfc::uplink::unexplained_points(mesh.positions(), mesh.vertex_labels(), parts,
                                                    options_.max_unexplained_points, options_.position_bits);
    } else if (!recent_parts_.empty() || in.superquadric_set().summary()) {
      host().warn("no segmented mesh of scan " + std::to_string(in.frame_id()) + " among the last " +
                  std::to_string(recent_parts_.size()) + " on input 'parts': the report carries no unexplained points");
    }
    auto report = sfc::uplink::build_report(origin(in), parts, {options_.vehicle_id, options_.speed_m_per_s},
                                            std::move(unexplained), {set.details(), set.summary()});
    const bool final_model = report.inspection.final_model;
    const auto inspection = report.inspection.inspection_id;
    const auto seq = uplink_->publish(std::move(report));
    host().debug("report " + std::to_string(seq) + ": scan " + std::to_string(in.frame_id()) + ", " +
                 std::to_string(parts.size()) + " parts" +
                 (inspection != 0 ? ", inspection " + std::to_string(inspection) + (final_model ? " (final)" : " (provisional)")
                                  : std::string()));
  }

  void remember_parts(const sfc::Frame& in) {
    recent_parts_.push_back(in);
    // Fitting lags segmentation by a frame or two at most; a few meshes cover it.
    while (recent_parts_.size() > 4) recent_parts_.pop_front();
    if (pending_ && (pending_.frame_id() == in.frame_id() || in.frame_id() > pending_.frame_id())) flush_pending();
  }

  void publish_geometry(const sfc::Frame& in) {
    if (in.type() == SFC_FRAME_POINT_CLOUD) {
      auto cloud = in.point_cloud();
      uplink_->publish(sfc::uplink::build_geometry(origin(in), cloud.positions(), {}, options_.position_bits));
      return;
    }
    auto mesh = in.mesh();
    uplink_->publish(sfc::uplink::build_geometry(origin(in), mesh.positions(), mesh.indices(), options_.position_bits));
  }

  sfc::uplink::UplinkOptions options_;
  std::unique_ptr<sfc::uplink::Uplink> uplink_;
  std::deque<sfc::Frame> recent_parts_;
  sfc::Frame pending_;  // a report waiting for its mesh
};

constexpr sfc_port inputs[] = {
    {"reports", SFC_FRAME_SUPERQUADRIC_SET, "fitted parts: one report per set"},
    {"parts", SFC_FRAME_LABELED_MESH, "optional: the segmented mesh, for the points no part explains"},
    {"alarms", SFC_FRAME_ALARM, "alarms to their collection points"},
    {"health", SFC_FRAME_HEALTH, "brick.health, published and used to notice subscribers while idle"},
    {"geometry", SFC_FRAME_ANY, "meshes or point clouds to send as Draco geometry blobs"},
};

}  // namespace

SFC_PLUGIN(DdsPublisher, "dds-publisher", "1.0.0",
           "publishes reports, alarms, health and geometry over Cyclone DDS to partitions, through a disk spool",
           SFC_KIND_COMMS, inputs, sfc::no_ports, R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "domain":     {"type": "integer", "minimum": 0, "maximum": 230, "default": 0, "description": "DDS domain id"},
    "dds_config": {"type": "string", "format": "path", "default": "", "description": "Cyclone XML config; empty: CYCLONEDDS_URI"},
    "security": {
      "type": "object",
      "additionalProperties": false,
      "description": "DDS Security (docs/comms.md): all six files or none; relative to the manifest",
      "properties": {
        "identity_ca":          {"type": "string", "format": "path", "description": "PEM certificate of the identity CA"},
        "identity_certificate": {"type": "string", "format": "path", "description": "this brick's PEM certificate"},
        "private_key":          {"type": "string", "format": "path", "description": "its unencrypted PEM key"},
        "permissions_ca":       {"type": "string", "format": "path", "description": "PEM certificate of the permissions CA"},
        "governance":           {"type": "string", "format": "path", "description": "S/MIME-signed governance document"},
        "permissions":          {"type": "string", "format": "path", "description": "S/MIME-signed permissions of this brick"},
        "library_dir":          {"type": "string", "format": "path", "description": "Cyclone's security plugins; empty: found at build time"}
      }
    },
    "routes": {
      "type": "object",
      "additionalProperties": false,
      "description": "where each topic goes: partitions (collection points) and history kept for late joiners",
      "properties": {
        "reports":  {"type": "object", "additionalProperties": false, "properties": {
                       "partitions": {"type": "array", "items": {"type": "string", "minLength": 1}, "minItems": 1, "default": ["operator"]},
                       "history":    {"type": "integer", "minimum": 0, "maximum": 100000, "default": 32, "description": "0 = keep all"}}},
        "alarms":   {"type": "object", "additionalProperties": false, "properties": {
                       "partitions": {"type": "array", "items": {"type": "string", "minLength": 1}, "minItems": 1, "default": ["operator"]},
                       "history":    {"type": "integer", "minimum": 0, "maximum": 100000, "default": 32}}},
        "health":   {"type": "object", "additionalProperties": false, "properties": {
                       "partitions": {"type": "array", "items": {"type": "string", "minLength": 1}, "minItems": 1, "default": ["operator"]},
                       "history":    {"type": "integer", "minimum": 0, "maximum": 100000, "default": 1}}},
        "geometry": {"type": "object", "additionalProperties": false, "properties": {
                       "partitions": {"type": "array", "items": {"type": "string", "minLength": 1}, "minItems": 1, "default": ["operator"]},
                       "history":    {"type": "integer", "minimum": 0, "maximum": 100000, "default": 2}}}
      }
    },
    "spool": {
      "type": "object",
      "additionalProperties": false,
      "properties": {
        "directory":   {"type": "string", "format": "path", "default": "", "description": "empty: $STATE_DIRECTORY/spool, else $XDG_STATE_HOME/sfc/BRICK/spool, else ~/.local/state/sfc/BRICK/spool"},
        "max_records": {"type": "integer", "minimum": 1, "default": 10000, "description": "per topic; the oldest are dropped beyond it"},
        "max_mb":      {"type": "number", "exclusiveMinimum": 0, "default": 256, "description": "per topic"},
        "fsync":       {"type": "boolean", "default": true}
      }
    },
    "ack_timeout":  {"type": "number", "minimum": 0, "maximum": 60, "default": 0.5, "description": "seconds to wait after a write for subscribers' acknowledgements"},
    "ack_hold":     {"type": "number", "minimum": 0, "maximum": 60, "default": 2, "description": "seconds a subscriber must stay matched after acknowledging a record before the spool lets it go"},
    "retry_period": {"type": "number", "exclusiveMinimum": 0, "default": 5, "description": "seconds between attempts to join DDS after a failure"},
    "vehicle_id":   {"type": "string", "default": "", "description": "put in every report's pass metadata"},
    "speed":        {"type": "number", "minimum": 0, "default": 0, "description": "pass speed in m/s for the reports"},
    "unexplained_points": {
      "type": "object",
      "additionalProperties": false,
      "properties": {
        "max":           {"type": "integer", "minimum": 0, "default": 20000, "description": "points sent per report; 0 = none"},
        "position_bits": {"type": "integer", "minimum": 4, "maximum": 30, "default": 12, "description": "Draco quantization"}
      }
    }
  }
})json");
