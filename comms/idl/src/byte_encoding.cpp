#include "sfc/idl/byte_encoding.hpp"

#include <bit>
#include <cstring>
#include <string>

#include "sfc/idl/validation.hpp"

namespace sfc::idl {
namespace {

constexpr std::uint8_t kMagic[4] = {'S', 'F', 'C', 'R'};
// 2 appended the parts' primitive and details and the report's inspection; 1 (records spooled
// before) is still read, its new fields at their defaults.
constexpr std::uint16_t kVersion = 2;
constexpr std::uint16_t kOldestVersion = 1;

std::uint16_t version_of(std::span<const std::uint8_t> bytes) {
  return static_cast<std::uint16_t>(bytes[4] | (bytes[5] << 8));
}

class Out {
 public:
  explicit Out(TypeTag tag) {
    bytes_.reserve(256);
    for (std::uint8_t b : kMagic) bytes_.push_back(b);
    u16(kVersion);
    u16(static_cast<std::uint16_t>(tag));
  }
  template <class U>
  void unsigned_le(U v) {
    for (std::size_t i = 0; i < sizeof(U); ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u16(std::uint16_t v) { unsigned_le(v); }
  void u32(std::uint32_t v) { unsigned_le(v); }
  void u64(std::uint64_t v) { unsigned_le(v); }
  void i32(std::int32_t v) { unsigned_le(static_cast<std::uint32_t>(v)); }
  void i64(std::int64_t v) { unsigned_le(static_cast<std::uint64_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void boolean(bool v) { bytes_.push_back(v ? 1 : 0); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void blob(const std::vector<std::uint8_t>& b) {
    u32(static_cast<std::uint32_t>(b.size()));
    bytes_.insert(bytes_.end(), b.begin(), b.end());
  }
  void pose(const Pose& p) {
    for (double v : p.position) f64(v);
    for (double v : p.orientation) f64(v);
  }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class In {
 public:
  In(std::span<const std::uint8_t> bytes, TypeTag expected) : bytes_(bytes) {
    const TypeTag tag = encoded_type(bytes);
    if (tag != expected) {
      fail("type tag", std::to_string(static_cast<int>(tag)),
           "== " + std::to_string(static_cast<int>(expected)));
    }
    version_ = version_of(bytes);
    pos_ = 8;
  }
  std::uint16_t version() const { return version_; }
  template <class U>
  U unsigned_le(const char* field) {
    need(sizeof(U), field);
    U v = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(static_cast<U>(bytes_[pos_ + i]) << (8 * i));
    pos_ += sizeof(U);
    return v;
  }
  std::uint16_t u16(const char* f) { return unsigned_le<std::uint16_t>(f); }
  std::uint32_t u32(const char* f) { return unsigned_le<std::uint32_t>(f); }
  std::uint64_t u64(const char* f) { return unsigned_le<std::uint64_t>(f); }
  std::int32_t i32(const char* f) { return static_cast<std::int32_t>(u32(f)); }
  std::int64_t i64(const char* f) { return static_cast<std::int64_t>(u64(f)); }
  float f32(const char* f) { return std::bit_cast<float>(u32(f)); }
  double f64(const char* f) { return std::bit_cast<double>(u64(f)); }
  bool boolean(const char* f) {
    const std::uint8_t v = unsigned_le<std::uint8_t>(f);
    if (v > 1) fail(f, std::to_string(v), "0 (false) or 1 (true)");
    return v == 1;
  }
  std::string str(const char* f) {
    const std::uint32_t n = u32(f);
    need(n, f);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  std::vector<std::uint8_t> blob(const char* f) {
    const std::uint32_t n = u32(f);
    need(n, f);
    std::vector<std::uint8_t> b(bytes_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                bytes_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
    pos_ += n;
    return b;
  }
  // Element counts are bounded by the bytes left so a corrupt count cannot request gigabytes.
  std::uint32_t count(const char* f, std::size_t min_element_size) {
    const std::uint32_t n = u32(f);
    if (static_cast<std::size_t>(n) * min_element_size > bytes_.size() - pos_) need(static_cast<std::size_t>(n) * min_element_size, f);
    return n;
  }
  Pose pose(const char* f) {
    Pose p;
    for (double& v : p.position) v = f64(f);
    for (double& v : p.orientation) v = f64(f);
    return p;
  }
  void finish() const {
    if (pos_ != bytes_.size()) {
      fail("trailing bytes", std::to_string(bytes_.size() - pos_), "== 0");
    }
  }

 private:
  void need(std::size_t n, const char* field) const {
    if (bytes_.size() - pos_ < n) {
      fail(std::string("bytes left for ") + field, std::to_string(bytes_.size() - pos_),
           ">= " + std::to_string(n) + " (the buffer is truncated)");
    }
  }
  [[noreturn]] static void fail(const std::string& what, const std::string& value, const std::string& constraint) {
    throw MalformedSample("encoded report: " + what + " = " + value + ". Violated constraint: " + constraint);
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  std::uint16_t version_ = kVersion;
};

}  // namespace

TypeTag encoded_type(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 4) != 0) {
    throw MalformedSample("encoded report: header of " + std::to_string(bytes.size()) +
                          " bytes does not start with \"SFCR\". Violated constraint: an sfc::idl::encode() buffer");
  }
  const std::uint16_t version = version_of(bytes);
  if (version < kOldestVersion || version > kVersion) {
    throw MalformedSample("encoded report: format version = " + std::to_string(version) + ". Violated constraint: " +
                          std::to_string(kOldestVersion) + " <= version <= " + std::to_string(kVersion) +
                          " (a record of a newer brick version?)");
  }
  const std::uint16_t tag = static_cast<std::uint16_t>(bytes[6] | (bytes[7] << 8));
  if (tag < 1 || tag > 4) {
    throw MalformedSample("encoded report: type tag = " + std::to_string(tag) + ". Violated constraint: 1 <= tag <= 4");
  }
  return static_cast<TypeTag>(tag);
}

std::vector<std::uint8_t> encode(const SuperquadricReport& v) {
  Out o(TypeTag::superquadric_report);
  o.str(v.brick_id);
  o.u64(v.sequence_number);
  o.u64(v.scan_id);
  o.i64(v.time_ns);
  o.str(v.pass.vehicle_id);
  o.str(v.pass.pass_id);
  o.u32(v.pass.pass_index);
  o.f32(v.pass.speed_m_per_s);
  o.pose(v.sensor_pose);
  for (float f : v.quantization.origin) o.f32(f);
  for (float f : v.quantization.step) o.f32(f);
  o.u32(static_cast<std::uint32_t>(v.parts.size()));
  for (const auto& p : v.parts) {
    o.u32(p.label);
    for (std::uint16_t c : p.codes) o.u16(c);
    o.f32(p.residual.mean_m);
    o.f32(p.residual.median_m);
    o.f32(p.residual.p95_m);
    o.f32(p.residual.inlier_fraction);
    o.u32(p.point_count);
    o.i32(static_cast<std::int32_t>(p.primitive));
    o.f32(p.seen_fraction);
    o.f32(p.area_m2);
    o.u32(p.prior_mask);
  }
  o.u32(v.unexplained_point_count);
  o.blob(v.unexplained_points_draco);
  o.u64(v.inspection.inspection_id);
  o.u32(v.inspection.pass_count);
  o.boolean(v.inspection.final_model);
  o.f32(v.inspection.coverage);
  o.f32(v.inspection.registration_rms_m);
  o.f32(v.inspection.seen_area_m2);
  o.pose(v.inspection.vehicle_frame);
  return o.take();
}

template <>
SuperquadricReport decode<SuperquadricReport>(std::span<const std::uint8_t> bytes) {
  In in(bytes, TypeTag::superquadric_report);
  SuperquadricReport v;
  v.brick_id = in.str("brick_id");
  v.sequence_number = in.u64("sequence_number");
  v.scan_id = in.u64("scan_id");
  v.time_ns = in.i64("time_ns");
  v.pass.vehicle_id = in.str("pass.vehicle_id");
  v.pass.pass_id = in.str("pass.pass_id");
  v.pass.pass_index = in.u32("pass.pass_index");
  v.pass.speed_m_per_s = in.f32("pass.speed_m_per_s");
  v.sensor_pose = in.pose("sensor_pose");
  for (float& f : v.quantization.origin) f = in.f32("quantization.origin");
  for (float& f : v.quantization.step) f = in.f32("quantization.step");
  const bool inspections = in.version() >= 2;   // version 1 records carry neither details nor inspection
  v.parts.resize(in.count("parts", 4 + 2 * kParameterCount + 20 + (inspections ? 16 : 0)));
  for (auto& p : v.parts) {
    p.label = in.u32("parts.label");
    for (std::uint16_t& c : p.codes) c = in.u16("parts.codes");
    p.residual.mean_m = in.f32("parts.residual.mean_m");
    p.residual.median_m = in.f32("parts.residual.median_m");
    p.residual.p95_m = in.f32("parts.residual.p95_m");
    p.residual.inlier_fraction = in.f32("parts.residual.inlier_fraction");
    p.point_count = in.u32("parts.point_count");
    if (!inspections) continue;
    p.primitive = static_cast<PartPrimitive>(in.i32("parts.primitive"));   // range: validate()
    p.seen_fraction = in.f32("parts.seen_fraction");
    p.area_m2 = in.f32("parts.area_m2");
    p.prior_mask = in.u32("parts.prior_mask");
  }
  v.unexplained_point_count = in.u32("unexplained_point_count");
  v.unexplained_points_draco = in.blob("unexplained_points_draco");
  if (inspections) {
    v.inspection.inspection_id = in.u64("inspection.inspection_id");
    v.inspection.pass_count = in.u32("inspection.pass_count");
    v.inspection.final_model = in.boolean("inspection.final_model");
    v.inspection.coverage = in.f32("inspection.coverage");
    v.inspection.registration_rms_m = in.f32("inspection.registration_rms_m");
    v.inspection.seen_area_m2 = in.f32("inspection.seen_area_m2");
    v.inspection.vehicle_frame = in.pose("inspection.vehicle_frame");
  }
  in.finish();
  validate(v);
  return v;
}

std::vector<std::uint8_t> encode(const Alarm& v) {
  Out o(TypeTag::alarm);
  o.str(v.brick_id);
  o.u64(v.sequence_number);
  o.i64(v.time_ns);
  o.str(v.kind);
  o.i32(static_cast<std::int32_t>(v.level));
  o.f64(v.value);
  o.str(v.unit);
  o.pose(v.location);
  o.str(v.message);
  return o.take();
}

template <>
Alarm decode<Alarm>(std::span<const std::uint8_t> bytes) {
  In in(bytes, TypeTag::alarm);
  Alarm v;
  v.brick_id = in.str("brick_id");
  v.sequence_number = in.u64("sequence_number");
  v.time_ns = in.i64("time_ns");
  v.kind = in.str("kind");
  const std::int32_t level = in.i32("level");
  if (level < 0 || level > 3) {
    throw MalformedSample("encoded Alarm: level = " + std::to_string(level) + ". Violated constraint: 0 <= level <= 3");
  }
  v.level = static_cast<AlarmLevel>(level);
  v.value = in.f64("value");
  v.unit = in.str("unit");
  v.location = in.pose("location");
  v.message = in.str("message");
  in.finish();
  validate(v);
  return v;
}

std::vector<std::uint8_t> encode(const BrickHealth& v) {
  Out o(TypeTag::brick_health);
  o.str(v.brick_id);
  o.u64(v.sequence_number);
  o.i64(v.time_ns);
  o.u32(static_cast<std::uint32_t>(v.modules.size()));
  for (const auto& m : v.modules) {
    o.str(m.name);
    o.i32(static_cast<std::int32_t>(m.state));
    o.u64(m.frames_in);
    o.u64(m.frames_out);
    o.u64(m.drops);
    o.u64(m.errors);
    o.u32(m.restarts);
    o.f32(m.latency_ms);
    o.str(m.last_error);
  }
  return o.take();
}

template <>
BrickHealth decode<BrickHealth>(std::span<const std::uint8_t> bytes) {
  In in(bytes, TypeTag::brick_health);
  BrickHealth v;
  v.brick_id = in.str("brick_id");
  v.sequence_number = in.u64("sequence_number");
  v.time_ns = in.i64("time_ns");
  v.modules.resize(in.count("modules", 48));
  for (auto& m : v.modules) {
    m.name = in.str("modules.name");
    const std::int32_t state = in.i32("modules.state");
    if (state < 0 || state > 5) {
      throw MalformedSample("encoded BrickHealth: modules.state = " + std::to_string(state) +
                            ". Violated constraint: 0 <= state <= 5");
    }
    m.state = static_cast<ModuleState>(state);
    m.frames_in = in.u64("modules.frames_in");
    m.frames_out = in.u64("modules.frames_out");
    m.drops = in.u64("modules.drops");
    m.errors = in.u64("modules.errors");
    m.restarts = in.u32("modules.restarts");
    m.latency_ms = in.f32("modules.latency_ms");
    m.last_error = in.str("modules.last_error");
  }
  in.finish();
  validate(v);
  return v;
}

std::vector<std::uint8_t> encode(const GeometryBlob& v) {
  Out o(TypeTag::geometry_blob);
  o.str(v.brick_id);
  o.u64(v.sequence_number);
  o.u64(v.scan_id);
  o.i64(v.time_ns);
  o.i32(static_cast<std::int32_t>(v.kind));
  o.u32(v.vertex_count);
  o.u32(v.face_count);
  o.blob(v.draco);
  return o.take();
}

template <>
GeometryBlob decode<GeometryBlob>(std::span<const std::uint8_t> bytes) {
  In in(bytes, TypeTag::geometry_blob);
  GeometryBlob v;
  v.brick_id = in.str("brick_id");
  v.sequence_number = in.u64("sequence_number");
  v.scan_id = in.u64("scan_id");
  v.time_ns = in.i64("time_ns");
  const std::int32_t kind = in.i32("kind");
  if (kind < 0 || kind > 1) {
    throw MalformedSample("encoded GeometryBlob: kind = " + std::to_string(kind) + ". Violated constraint: 0 <= kind <= 1");
  }
  v.kind = static_cast<GeometryKind>(kind);
  v.vertex_count = in.u32("vertex_count");
  v.face_count = in.u32("face_count");
  v.draco = in.blob("draco");
  in.finish();
  validate(v);
  return v;
}

}  // namespace sfc::idl
