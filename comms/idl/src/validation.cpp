#include "sfc/idl/validation.hpp"

#include <cmath>
#include <sstream>
#include <type_traits>

namespace sfc::idl {
namespace {

class Checker {
 public:
  // The sample's name is only spelt out when something fails: validation runs on every sample.
  Checker(const char* type, const std::string& brick_id, std::uint64_t seq)
      : type_(type), brick_id_(brick_id), seq_(seq) {}

  template <class V>
  [[noreturn]] void fail(const std::string& field, const V& value, const std::string& constraint) const {
    std::ostringstream msg;
    msg << type_ << " '" << brick_id_ << "' #" << seq_ << ": " << field << " = " << value
        << ". Violated constraint: " << constraint;
    throw MalformedSample(msg.str());
  }

  // A field is named by a string or by a function that spells it (an indexed name), called only on failure.
  template <class Field>
  static std::string name_of(const Field& field) {
    if constexpr (std::is_invocable_v<const Field&>) return field();
    else return std::string(field);
  }
  template <class Field>
  void finite(const Field& field, double v) const {
    if (!std::isfinite(v)) fail(name_of(field), v, "finite");
  }
  template <class Field>
  void finite_non_negative(const Field& field, double v) const {
    if (!std::isfinite(v) || v < 0.0) fail(name_of(field), v, "finite and >= 0");
  }
  template <class Field>
  void fraction(const Field& field, double v) const {
    if (!(v >= 0.0 && v <= 1.0)) {
      const std::string name = name_of(field);
      fail(name, v, "0 <= " + name.substr(name.rfind('.') + 1) + " <= 1");
    }
  }
  template <class Field>
  void non_empty(const Field& field, const std::string& v) const {
    if (v.empty()) fail(name_of(field), "\"\"", "non-empty");
  }
  void pose(const char* field, const Pose& p) const {
    double norm2 = 0.0;
    auto element = [&](const char* member, std::size_t i) {
      return [=] { return std::string(field) + "." + member + "[" + std::to_string(i) + "]"; };
    };
    for (std::size_t i = 0; i < 3; ++i) finite(element("position", i), p.position[i]);
    for (std::size_t i = 0; i < 4; ++i) {
      finite(element("orientation", i), p.orientation[i]);
      norm2 += p.orientation[i] * p.orientation[i];
    }
    // A quaternion is a rotation only when it is a unit; 1e-3 leaves room for float round trips.
    if (std::abs(std::sqrt(norm2) - 1.0) > 1e-3)
      fail("|" + std::string(field) + ".orientation|", std::sqrt(norm2), "|q| == 1 within 1e-3");
  }

 private:
  const char* type_;
  const std::string& brick_id_;
  std::uint64_t seq_;
};

}  // namespace

void validate(const SuperquadricReport& r) {
  const Checker c("SuperquadricReport", r.brick_id, r.sequence_number);
  c.non_empty("brick_id", r.brick_id);
  c.finite_non_negative("pass.speed_m_per_s", r.pass.speed_m_per_s);
  c.pose("sensor_pose", r.sensor_pose);
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    c.finite([i] { return "quantization.origin[" + std::to_string(i) + "]"; }, r.quantization.origin[i]);
    c.finite_non_negative([i] { return "quantization.step[" + std::to_string(i) + "]"; }, r.quantization.step[i]);
  }
  for (std::size_t i = 0; i < r.parts.size(); ++i) {
    auto residual = [i](const char* member) {
      return [=] { return "parts[" + std::to_string(i) + "].residual." + member; };
    };
    c.finite_non_negative(residual("mean_m"), r.parts[i].residual.mean_m);
    c.finite_non_negative(residual("median_m"), r.parts[i].residual.median_m);
    c.finite_non_negative(residual("p95_m"), r.parts[i].residual.p95_m);
    c.fraction(residual("inlier_fraction"), r.parts[i].residual.inlier_fraction);
    const SuperquadricPart& p = r.parts[i];
    auto member = [i](const char* name) { return [=] { return "parts[" + std::to_string(i) + "]." + name; }; };
    const auto primitive = static_cast<std::int32_t>(p.primitive);
    if (primitive < 0 || primitive > 1)
      c.fail(member("primitive")(), primitive, "0 (PRIMITIVE_SUPERQUADRIC) or 1 (PRIMITIVE_PLANAR_PATCH)");
    c.fraction(member("seen_fraction"), p.seen_fraction);
    c.finite_non_negative(member("area_m2"), p.area_m2);
    if (p.prior_mask >> kParameterCount != 0) {
      std::ostringstream value;
      value << "0x" << std::hex << p.prior_mask;
      c.fail(member("prior_mask")(), value.str(), "prior_mask < 0x8000 (one bit per parameter, 15 parameters)");
    }
  }
  c.fraction("inspection.coverage", r.inspection.coverage);
  c.finite_non_negative("inspection.registration_rms_m", r.inspection.registration_rms_m);
  c.finite_non_negative("inspection.seen_area_m2", r.inspection.seen_area_m2);
  c.pose("inspection.vehicle_frame", r.inspection.vehicle_frame);
  const bool has_points = r.unexplained_point_count > 0;
  if (has_points != !r.unexplained_points_draco.empty()) {
    std::ostringstream value;
    value << r.unexplained_point_count << " with " << r.unexplained_points_draco.size() << " Draco bytes";
    c.fail("unexplained_point_count", value.str(),
           "unexplained_point_count > 0 exactly when unexplained_points_draco is non-empty");
  }
}

void validate(const Alarm& a) {
  const Checker c("Alarm", a.brick_id, a.sequence_number);
  c.non_empty("brick_id", a.brick_id);
  c.non_empty("kind", a.kind);
  c.finite("value", a.value);
  c.pose("location", a.location);
}

void validate(const BrickHealth& h) {
  const Checker c("BrickHealth", h.brick_id, h.sequence_number);
  c.non_empty("brick_id", h.brick_id);
  for (std::size_t i = 0; i < h.modules.size(); ++i) {
    auto module = [i](const char* member) { return [=] { return "modules[" + std::to_string(i) + "]." + member; }; };
    c.non_empty(module("name"), h.modules[i].name);
    c.finite_non_negative(module("latency_ms"), h.modules[i].latency_ms);
  }
}

void validate(const GeometryBlob& b) {
  const Checker c("GeometryBlob", b.brick_id, b.sequence_number);
  c.non_empty("brick_id", b.brick_id);
  if (b.draco.empty()) c.fail("length(draco)", 0, "> 0");
  if (b.kind == GeometryKind::point_cloud && b.face_count != 0)
    c.fail("face_count", b.face_count, "face_count == 0 when kind == point_cloud");
}

}  // namespace sfc::idl
