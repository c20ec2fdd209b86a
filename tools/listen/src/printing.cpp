#include "sfc/listen/printing.hpp"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace sfc::listen {

namespace {

// How long ago the report's scan was acquired (its last profile), in ms: the brick's whole latency.
double age_ms(std::int64_t time_ns) {
  if (time_ns <= 0) return 0.0;
  const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch());
  return static_cast<double>(now.count() - time_ns) * 1e-6;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string format_report(const idl::SuperquadricReport& r, const std::vector<compress::ParameterVector>& parameters,
                          double latency_ms, bool json) {
  if (json) {
    nlohmann::json parts = nlohmann::json::array();
    for (std::size_t p = 0; p < r.parts.size(); ++p) {
      std::vector<double> bound(compress::kParameterCount);
      for (std::size_t i = 0; i < compress::kParameterCount; ++i) bound[i] = 0.5 * r.quantization.step[i];
      parts.push_back({{"label", r.parts[p].label},
                       {"parameters", parameters[p]},
                       {"error_bound", bound},
                       {"residual", {{"mean_m", r.parts[p].residual.mean_m}, {"median_m", r.parts[p].residual.median_m},
                                     {"p95_m", r.parts[p].residual.p95_m},
                                     {"inlier_fraction", r.parts[p].residual.inlier_fraction}}},
                       {"point_count", r.parts[p].point_count},
                       {"primitive", idl::to_string(r.parts[p].primitive)},
                       {"seen_fraction", r.parts[p].seen_fraction},
                       {"area_m2", r.parts[p].area_m2},
                       {"prior_mask", r.parts[p].prior_mask}});
    }
    const auto& i = r.inspection;
    const nlohmann::json doc = {
        {"type", "report"}, {"brick_id", r.brick_id}, {"sequence", r.sequence_number}, {"scan_id", r.scan_id},
        {"time_ns", r.time_ns}, {"latency_ms", latency_ms}, {"age_ms", age_ms(r.time_ns)},
        {"pass", {{"vehicle_id", r.pass.vehicle_id}, {"pass_id", r.pass.pass_id}, {"pass_index", r.pass.pass_index},
                  {"speed_m_per_s", r.pass.speed_m_per_s}}},
        {"sensor_pose", {{"position", r.sensor_pose.position}, {"orientation", r.sensor_pose.orientation}}},
        {"parts", parts}, {"unexplained_point_count", r.unexplained_point_count},
        {"unexplained_points_draco_bytes", r.unexplained_points_draco.size()},
        {"inspection", {{"inspection_id", i.inspection_id}, {"pass_count", i.pass_count}, {"final_model", i.final_model},
                        {"coverage", i.coverage}, {"registration_rms_m", i.registration_rms_m},
                        {"seen_area_m2", i.seen_area_m2},
                        {"vehicle_frame", {{"position", i.vehicle_frame.position},
                                           {"orientation", i.vehicle_frame.orientation}}}}}};
    return doc.dump() + "\n";
  }
  std::ostringstream out;
  const auto& i = r.inspection;
  out << "report " << r.brick_id << " #" << r.sequence_number << "  scan " << r.scan_id;
  if (!r.pass.vehicle_id.empty()) out << "  vehicle " << r.pass.vehicle_id;
  if (i.inspection_id != 0) {
    // A progress report is superseded by a later one; the final one is the inspection's model.
    out << "  inspection " << i.inspection_id << (i.final_model ? " final" : " provisional") << " after pass "
        << r.pass.pass_index;
  }
  if (!r.pass.pass_id.empty()) out << "  pass " << r.pass.pass_id;
  if (i.pass_count > 0) {
    out << "  " << i.pass_count << (i.pass_count == 1 ? " pass" : " passes") << "  coverage "
        << fixed(100.0 * i.coverage, 1) << " %  registration rms " << fixed(1000.0 * i.registration_rms_m, 2) << " mm";
  }
  out << "  " << r.parts.size() << " parts  " << r.unexplained_point_count << " unexplained points"
      << "  latency " << fixed(latency_ms, 1) << " ms  age " << fixed(age_ms(r.time_ns), 0) << " ms\n";
  for (std::size_t p = 0; p < r.parts.size(); ++p) {
    const auto& v = parameters[p];
    out << "  part " << r.parts[p].label << " "
        << (r.parts[p].primitive == idl::PartPrimitive::planar_patch ? "planar patch" : "superquadric");
    // 0 is "not measured" (a report of the per-image chain): a fitted part always shows some of itself.
    if (r.parts[p].seen_fraction > 0.0F) out << " seen " << fixed(100.0 * r.parts[p].seen_fraction, 0) << " %";
    out << ": size " << fixed(v[0], 3) << " " << fixed(v[1], 3) << " " << fixed(v[2], 3)
        << " m  eps " << fixed(v[3], 2) << " " << fixed(v[4], 2) << "  at (" << fixed(v[8], 3) << ", " << fixed(v[9], 3)
        << ", " << fixed(v[10], 3) << ") m  taper " << fixed(v[11], 2) << " " << fixed(v[12], 2) << "  bend "
        << fixed(v[13], 2) << "/m  residual mean " << fixed(1000.0 * r.parts[p].residual.mean_m, 1) << " mm  p95 "
        << fixed(1000.0 * r.parts[p].residual.p95_m, 1) << " mm  "
        << r.parts[p].point_count << " points\n";
  }
  return out.str();
}

std::string format_alarm(const idl::Alarm& a, double latency_ms, bool json) {
  if (json) {
    return nlohmann::json({{"type", "alarm"}, {"brick_id", a.brick_id}, {"sequence", a.sequence_number},
                           {"time_ns", a.time_ns}, {"latency_ms", latency_ms}, {"kind", a.kind},
                           {"level", idl::to_string(a.level)}, {"value", a.value}, {"unit", a.unit},
                           {"location", a.location.position}, {"message", a.message}})
               .dump() +
           "\n";
  }
  std::ostringstream out;
  out << "ALARM " << idl::to_string(a.level) << " " << a.brick_id << " #" << a.sequence_number << "  " << a.kind << " "
      << a.value << " " << a.unit << "  at (" << fixed(a.location.position[0], 2) << ", "
      << fixed(a.location.position[1], 2) << ", " << fixed(a.location.position[2], 2) << ")";
  if (!a.message.empty()) out << "  " << a.message;
  out << "\n";
  return out.str();
}

std::string format_health(const idl::BrickHealth& h, bool json) {
  if (json) {
    nlohmann::json modules = nlohmann::json::array();
    for (const auto& m : h.modules) {
      modules.push_back({{"name", m.name}, {"state", idl::to_string(m.state)}, {"frames_in", m.frames_in},
                         {"frames_out", m.frames_out}, {"drops", m.drops}, {"errors", m.errors},
                         {"restarts", m.restarts}, {"latency_ms", m.latency_ms}, {"last_error", m.last_error}});
    }
    return nlohmann::json({{"type", "health"}, {"brick_id", h.brick_id}, {"sequence", h.sequence_number},
                           {"time_ns", h.time_ns}, {"modules", modules}})
               .dump() +
           "\n";
  }
  std::ostringstream out;
  out << "health " << h.brick_id << " #" << h.sequence_number << "\n";
  for (const auto& m : h.modules) {
    out << "  " << m.name << ": " << idl::to_string(m.state) << "  in " << m.frames_in << " out " << m.frames_out
        << " drops " << m.drops << " errors " << m.errors << " restarts " << m.restarts << "  " << fixed(m.latency_ms, 1)
        << " ms";
    if (!m.last_error.empty()) out << "  last error: " << m.last_error;
    out << "\n";
  }
  return out.str();
}

std::string format_blob(const idl::GeometryBlob& b, bool json) {
  if (json) {
    return nlohmann::json({{"type", "geometry"}, {"brick_id", b.brick_id}, {"sequence", b.sequence_number},
                           {"scan_id", b.scan_id}, {"kind", idl::to_string(b.kind)}, {"vertex_count", b.vertex_count},
                           {"face_count", b.face_count}, {"draco_bytes", b.draco.size()}})
               .dump() +
           "\n";
  }
  return "geometry " + b.brick_id + " #" + std::to_string(b.sequence_number) + "  " + idl::to_string(b.kind) + "  " +
         std::to_string(b.vertex_count) + " vertices " + std::to_string(b.face_count) + " faces  " +
         std::to_string(b.draco.size()) + " Draco bytes\n";
}

std::string format_sequence_event(const std::string& stream, std::uint64_t sequence, const SequenceEvent& e, bool json) {
  using Kind = SequenceEvent::Kind;
  if (e.kind == Kind::first || e.kind == Kind::next) return {};
  if (json) {
    nlohmann::json doc = {{"type", to_string(e.kind)}, {"stream", stream}, {"sequence", sequence}};
    if (e.kind == Kind::gap) {
      doc["missing_from"] = e.missing_from;
      doc["missing_to"] = e.missing_to;
    }
    return doc.dump() + "\n";
  }
  if (e.kind == Kind::gap) {
    return "GAP " + stream + ": #" + std::to_string(e.missing_from) + ".." + std::to_string(e.missing_to) + " missing (" +
           std::to_string(e.missing_to - e.missing_from + 1) + ") before #" + std::to_string(sequence) + "\n";
  }
  if (e.kind == Kind::duplicate) return "DUPLICATE " + stream + " #" + std::to_string(sequence) + "\n";
  return "LATE " + stream + " #" + std::to_string(sequence) + " (fills an earlier gap)\n";
}

std::string format_error(const std::string& what, const std::string& message, bool json) {
  if (json) return nlohmann::json({{"type", "error"}, {"what", what}, {"message", message}}).dump() + "\n";
  return "ERROR " + what + ": " + message + "\n";
}

}  // namespace sfc::listen
