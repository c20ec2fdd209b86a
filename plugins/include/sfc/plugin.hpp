// The C++ face of the SFC Brick plugin ABI (header-only; no library to link).
//
// A plugin author writes a class with a constructor taking the host and the validated config,
// overrides what it needs, and declares the descriptor with SFC_PLUGIN. The generated entry
// points catch every exception: std::exception becomes SFC_ERROR (the host restarts the module),
// sfc::FatalError becomes SFC_FATAL (no restart), with what() as the module's last error.
//
//   class Doubler : public sfc::Module {
//    public:
//     Doubler(sfc::Host& host, const nlohmann::json& config) : Module(host), gain_(config["gain"]) {}
//     void process(uint32_t, const sfc::Frame& in) override {
//       auto samples = in.signal_1d();
//       auto out = host().make_signal_1d(samples.count(), samples.sample_rate_hz(), samples.unit());
//       for (size_t i = 0; i < samples.count(); ++i) out.samples()[i] = gain_ * samples.samples()[i];
//       host().emit(0, std::move(out), in);   // carries timestamp, frame id and pose over
//     }
//    private:
//     double gain_;
//   };
//   constexpr sfc_port doubler_in[] = {{"in", SFC_FRAME_SIGNAL_1D, "samples"}};
//   constexpr sfc_port doubler_out[] = {{"out", SFC_FRAME_SIGNAL_1D, "samples times gain"}};
//   SFC_PLUGIN(Doubler, "doubler", "1.0.0", "multiplies samples", SFC_KIND_FUSION,
//              doubler_in, doubler_out, R"({"type":"object","properties":{"gain":{"type":"number","default":2}}})")
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "sfc/frame_layout.hpp"
#include "sfc/plugin.h"

namespace sfc {

// Thrown by a module that cannot work at all (missing device, impossible config): no restart.
class FatalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a module keeps what must outlive its process (a spool, vehicle references) when its
// manifest does not say: systemd's StateDirectory when the unit has one ($STATE_DIRECTORY, the
// first of its ':'-separated list), else $XDG_STATE_HOME/sfc/<brick>, else
// ~/.local/state/sfc/<brick>; then `name`. Throws std::runtime_error when none of them is set.
inline std::filesystem::path default_state_directory(std::string_view brick_id, std::string_view name) {
  if (const char* state = std::getenv("STATE_DIRECTORY"); state && *state) {
    const std::string first(state);
    return std::filesystem::path(first.substr(0, first.find(':'))) / name;
  }
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "sfc" / brick_id / name;
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".local" / "state" / "sfc" / brick_id / name;
  throw std::runtime_error("no state directory for '" + std::string(name) + "': set HOME, XDG_STATE_HOME or STATE_DIRECTORY");
}

namespace detail {
inline void copy_string(char* dst, size_t capacity, std::string_view src) {
  size_t n = std::min(src.size(), capacity - 1);
  std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}
inline std::string_view bounded(const char* s, size_t capacity) { return {s, strnlen(s, capacity)}; }

template <class T>
std::span<T> span_at(void* payload, const layout::Range& r) {
  return {reinterpret_cast<T*>(static_cast<char*>(payload) + r.offset), r.bytes / sizeof(T)};
}
}  // namespace detail

// Read-only typed views of a payload. The frame must outlive the view.
class RangeProfileView {
 public:
  explicit RangeProfileView(const sfc_frame& f) : h_(static_cast<const sfc_range_profile*>(f.payload)) {
    range_ = detail::span_at<const uint16_t>(f.payload, layout::range_profile(h_->columns)->range);
  }
  uint32_t columns() const { return h_->columns; }
  uint16_t bins() const { return h_->bins; }
  uint16_t no_measurement() const { return h_->no_measurement; }
  uint32_t profile_index() const { return h_->profile_index; }
  std::span<const uint16_t> range() const { return range_; }

 private:
  const sfc_range_profile* h_;
  std::span<const uint16_t> range_;
};

class RangeImageView {
 public:
  explicit RangeImageView(const sfc_frame& f) : h_(static_cast<const sfc_range_image*>(f.payload)) {
    auto l = *layout::range_image(h_->width, h_->height, h_->has_profile_poses);
    range_ = detail::span_at<const uint16_t>(f.payload, l.range);
    poses_ = detail::span_at<const sfc_pose>(f.payload, l.poses);
  }
  uint32_t width() const { return h_->width; }
  uint32_t height() const { return h_->height; }
  uint16_t bins() const { return h_->bins; }
  uint16_t no_measurement() const { return h_->no_measurement; }
  std::span<const uint16_t> range() const { return range_; }  // row-major, row = profile
  uint16_t at(uint32_t column, uint32_t profile) const { return range_[size_t{profile} * h_->width + column]; }
  std::span<const sfc_pose> profile_poses() const { return poses_; }  // empty when absent

 private:
  const sfc_range_image* h_;
  std::span<const uint16_t> range_;
  std::span<const sfc_pose> poses_;
};

class PointCloudView {
 public:
  explicit PointCloudView(const sfc_frame& f) : h_(static_cast<const sfc_point_cloud*>(f.payload)) {
    auto l = *layout::point_cloud(h_->count, h_->flags);
    xyz_ = detail::span_at<const float>(f.payload, l.xyz);
    normals_ = detail::span_at<const float>(f.payload, l.normals);
    labels_ = detail::span_at<const int32_t>(f.payload, l.labels);
  }
  uint64_t count() const { return h_->count; }
  uint32_t flags() const { return h_->flags; }
  std::span<const float> positions() const { return xyz_; }  // x0 y0 z0 x1 ...
  std::span<const float> normals() const { return normals_; }
  std::span<const int32_t> labels() const { return labels_; }

 private:
  const sfc_point_cloud* h_;
  std::span<const float> xyz_, normals_;
  std::span<const int32_t> labels_;
};

class MeshView {
 public:
  explicit MeshView(const sfc_frame& f) : h_(static_cast<const sfc_mesh*>(f.payload)) {
    auto l = *layout::mesh(h_->vertex_count, h_->triangle_count, h_->flags);
    xyz_ = detail::span_at<const float>(f.payload, l.xyz);
    normals_ = detail::span_at<const float>(f.payload, l.normals);
    indices_ = detail::span_at<const uint32_t>(f.payload, l.indices);
    vertex_labels_ = detail::span_at<const int32_t>(f.payload, l.vertex_labels);
    face_labels_ = detail::span_at<const int32_t>(f.payload, l.face_labels);
  }
  uint64_t vertex_count() const { return h_->vertex_count; }
  uint64_t triangle_count() const { return h_->triangle_count; }
  uint32_t flags() const { return h_->flags; }
  std::span<const float> positions() const { return xyz_; }
  std::span<const float> normals() const { return normals_; }
  std::span<const uint32_t> indices() const { return indices_; }
  std::span<const int32_t> vertex_labels() const { return vertex_labels_; }
  std::span<const int32_t> face_labels() const { return face_labels_; }

 private:
  const sfc_mesh* h_;
  std::span<const float> xyz_, normals_;
  std::span<const uint32_t> indices_;
  std::span<const int32_t> vertex_labels_, face_labels_;
};

class SuperquadricSetView {
 public:
  explicit SuperquadricSetView(const sfc_frame& f) {
    auto h = static_cast<const sfc_superquadric_set*>(f.payload);
    const auto l = *layout::superquadric_set(h->count, h->flags);
    parts_ = detail::span_at<const sfc_superquadric_part>(f.payload, l.parts);
    details_ = detail::span_at<const sfc_part_detail>(f.payload, l.details);
    if (h->flags & SFC_HAS_MODEL_SUMMARY)
      summary_ = detail::span_at<const sfc_model_summary>(f.payload, l.summary).data();
  }
  std::span<const sfc_superquadric_part> parts() const { return parts_; }
  // Empty, or one per part (ABI 1.2 producers that know what the data determined).
  std::span<const sfc_part_detail> details() const { return details_; }
  // Null unless the set describes a whole model (ABI 1.2).
  const sfc_model_summary* summary() const { return summary_; }

 private:
  std::span<const sfc_superquadric_part> parts_;
  std::span<const sfc_part_detail> details_;
  const sfc_model_summary* summary_ = nullptr;
};

class EncodedReportView {
 public:
  explicit EncodedReportView(const sfc_frame& f) : h_(static_cast<const sfc_encoded_report*>(f.payload)) {
    data_ = detail::span_at<const uint8_t>(f.payload, layout::encoded_report(h_->size)->items);
  }
  std::string_view content_type() const { return detail::bounded(h_->content_type, sizeof h_->content_type); }
  std::span<const uint8_t> data() const { return data_; }

 private:
  const sfc_encoded_report* h_;
  std::span<const uint8_t> data_;
};

class Signal1DView {
 public:
  explicit Signal1DView(const sfc_frame& f) : h_(static_cast<const sfc_signal_1d*>(f.payload)) {
    samples_ = detail::span_at<const double>(f.payload, layout::signal_1d(h_->count)->items);
  }
  double sample_rate_hz() const { return h_->sample_rate_hz; }
  uint64_t count() const { return h_->count; }
  std::string_view unit() const { return detail::bounded(h_->unit, sizeof h_->unit); }
  std::span<const double> samples() const { return samples_; }

 private:
  const sfc_signal_1d* h_;
  std::span<const double> samples_;
};

class HealthView {
 public:
  explicit HealthView(const sfc_frame& f) : h_(static_cast<const sfc_health*>(f.payload)) {
    modules_ = detail::span_at<const sfc_module_health>(f.payload, layout::health(h_->count)->items);
  }
  double uptime_s() const { return h_->uptime_s; }
  std::span<const sfc_module_health> modules() const { return modules_; }

 private:
  const sfc_health* h_;
  std::span<const sfc_module_health> modules_;
};

class AlarmView {
 public:
  explicit AlarmView(const sfc_frame& f) : h_(static_cast<const sfc_alarm*>(f.payload)) {}
  std::string_view kind() const { return detail::bounded(h_->kind, sizeof h_->kind); }
  sfc_alarm_level level() const { return static_cast<sfc_alarm_level>(h_->level); }
  double value() const { return h_->value; }
  std::string_view unit() const { return detail::bounded(h_->unit, sizeof h_->unit); }
  const sfc_pose& location() const { return h_->location; }
  std::string_view message() const { return detail::bounded(h_->message, sizeof h_->message); }
  const sfc_alarm& raw() const { return *h_; }

 private:
  const sfc_alarm* h_;
};

// A shared reference to an immutable frame. Copying retains, destruction releases.
// Frames handed to process() have passed the host's payload check for their type.
class Frame {
 public:
  Frame() = default;
  // Takes a reference the caller already holds.
  static Frame adopt(const sfc_host* host, const sfc_frame* f) { return Frame(host, f); }
  // Adds a reference to a frame the caller only borrows (as in process()).
  static Frame share(const sfc_host* host, const sfc_frame* f) {
    host->frame_retain(f);
    return Frame(host, f);
  }
  Frame(const Frame& o) : host_(o.host_), f_(o.f_) {
    if (f_) host_->frame_retain(f_);
  }
  Frame(Frame&& o) noexcept : host_(o.host_), f_(std::exchange(o.f_, nullptr)) {}
  Frame& operator=(Frame o) noexcept {
    std::swap(host_, o.host_);
    std::swap(f_, o.f_);
    return *this;
  }
  ~Frame() {
    if (f_) host_->frame_release(f_);
  }

  explicit operator bool() const { return f_ != nullptr; }
  const sfc_frame& raw() const { return *f_; }
  uint32_t type() const { return f_->type; }
  uint64_t sequence() const { return f_->sequence; }
  int64_t timestamp_ns() const { return f_->timestamp_ns; }
  uint64_t frame_id() const { return f_->frame_id; }
  const sfc_pose& pose() const { return f_->pose; }
  // The inspection it belongs to (ABI 1.2): 0 when none.
  uint64_t inspection_id() const { return f_->inspection_id; }
  uint32_t pass_index() const { return f_->pass_index; }
  uint32_t inspection_flags() const { return f_->inspection_flags; }
  bool ends_pass() const { return (f_->inspection_flags & (SFC_ENDS_PASS | SFC_ENDS_INSPECTION)) != 0; }
  bool ends_inspection() const { return (f_->inspection_flags & SFC_ENDS_INSPECTION) != 0; }
  std::string_view brick_id() const { return detail::bounded(f_->brick_id, sizeof f_->brick_id); }
  std::string_view source() const { return detail::bounded(f_->source, sizeof f_->source); }
  std::span<const uint8_t> payload() const {
    return {static_cast<const uint8_t*>(f_->payload), static_cast<size_t>(f_->payload_size)};
  }

  // Typed views; throw std::invalid_argument when the frame is of another type.
  RangeProfileView range_profile() const { return RangeProfileView(expect(SFC_FRAME_RANGE_PROFILE)); }
  RangeImageView range_image() const { return RangeImageView(expect(SFC_FRAME_RANGE_IMAGE)); }
  PointCloudView point_cloud() const { return PointCloudView(expect(SFC_FRAME_POINT_CLOUD)); }
  MeshView mesh() const {  // a labeled mesh is a mesh too
    return MeshView(type() == SFC_FRAME_LABELED_MESH ? *f_ : expect(SFC_FRAME_MESH));
  }
  SuperquadricSetView superquadric_set() const { return SuperquadricSetView(expect(SFC_FRAME_SUPERQUADRIC_SET)); }
  EncodedReportView encoded_report() const { return EncodedReportView(expect(SFC_FRAME_ENCODED_REPORT)); }
  Signal1DView signal_1d() const { return Signal1DView(expect(SFC_FRAME_SIGNAL_1D)); }
  HealthView health() const { return HealthView(expect(SFC_FRAME_HEALTH)); }
  AlarmView alarm() const { return AlarmView(expect(SFC_FRAME_ALARM)); }

 private:
  Frame(const sfc_host* host, const sfc_frame* f) : host_(host), f_(f) {}
  const sfc_frame& expect(uint32_t type) const {
    if (f_->type != type)
      throw std::invalid_argument(std::string("frame from '") + std::string(source()) + "' is a " +
                                  layout::type_name(f_->type) + ", expected a " + layout::type_name(type));
    return *f_;
  }
  const sfc_host* host_ = nullptr;
  const sfc_frame* f_ = nullptr;
};

// A frame being written: unique ownership until it is emitted. Typed builders below derive from it.
class OutFrame {
 public:
  OutFrame(const sfc_host* host, uint32_t type, uint64_t payload_size) : host_(host) {
    f_ = host->frame_create(host->context, type, payload_size);
    if (!f_) throw std::bad_alloc();
  }
  OutFrame(OutFrame&& o) noexcept : host_(o.host_), f_(std::exchange(o.f_, nullptr)) {}
  OutFrame& operator=(OutFrame&&) = delete;
  OutFrame(const OutFrame&) = delete;
  ~OutFrame() {
    if (f_) host_->frame_release(f_);
  }

  sfc_frame& raw() { return *f_; }
  void* payload() { return f_->payload; }
  void set_timestamp_ns(int64_t t) { f_->timestamp_ns = t; }
  void set_frame_id(uint64_t id) { f_->frame_id = id; }
  void set_pose(const sfc_pose& p) { f_->pose = p; }
  // Places the frame in an inspection (flags: SFC_ENDS_PASS, SFC_ENDS_INSPECTION, SFC_PROVISIONAL).
  void set_inspection(uint64_t inspection_id, uint32_t pass_index, uint32_t flags = 0) {
    f_->inspection_id = inspection_id;
    f_->pass_index = pass_index;
    f_->inspection_flags = flags;
  }
  // Carries timestamp, frame id, pose and inspection over from the frame this one was made from.
  void derive_from(const Frame& in) {
    f_->timestamp_ns = in.timestamp_ns();
    f_->frame_id = in.frame_id();
    f_->pose = in.pose();
    set_inspection(in.inspection_id(), in.pass_index(), in.inspection_flags());
  }
  sfc_frame* release() { return std::exchange(f_, nullptr); }

 protected:
  template <class T>
  T* header() {
    return static_cast<T*>(f_->payload);
  }
  template <class T>
  std::span<T> array(const layout::Range& r) {
    return detail::span_at<T>(f_->payload, r);
  }

 private:
  const sfc_host* host_;
  sfc_frame* f_ = nullptr;
};

namespace detail {
template <class L>
const L& checked(const std::optional<L>& l) {
  if (!l) throw std::length_error("frame payload too large");
  return *l;
}
}  // namespace detail

class RangeProfileOut : public OutFrame {
 public:
  RangeProfileOut(const sfc_host* h, uint32_t columns, uint16_t bins, uint16_t no_measurement, uint32_t index)
      : OutFrame(h, SFC_FRAME_RANGE_PROFILE, detail::checked(layout::range_profile(columns)).total) {
    *header<sfc_range_profile>() = {columns, bins, no_measurement, index, 0};
    range_ = array<uint16_t>(layout::range_profile(columns)->range);
  }
  std::span<uint16_t> range() { return range_; }

 private:
  std::span<uint16_t> range_;
};

class RangeImageOut : public OutFrame {
 public:
  RangeImageOut(const sfc_host* h, uint32_t width, uint32_t height, uint16_t bins, uint16_t no_measurement,
                bool profile_poses)
      : OutFrame(h, SFC_FRAME_RANGE_IMAGE, detail::checked(layout::range_image(width, height, profile_poses)).total) {
    *header<sfc_range_image>() = {width, height, bins, no_measurement, profile_poses ? 1u : 0u};
    auto l = *layout::range_image(width, height, profile_poses);
    range_ = array<uint16_t>(l.range);
    poses_ = array<sfc_pose>(l.poses);
  }
  std::span<uint16_t> range() { return range_; }
  std::span<sfc_pose> profile_poses() { return poses_; }

 private:
  std::span<uint16_t> range_;
  std::span<sfc_pose> poses_;
};

class PointCloudOut : public OutFrame {
 public:
  PointCloudOut(const sfc_host* h, uint64_t count, uint32_t flags)
      : OutFrame(h, SFC_FRAME_POINT_CLOUD, detail::checked(layout::point_cloud(count, flags)).total) {
    *header<sfc_point_cloud>() = {count, flags, 0};
    auto l = *layout::point_cloud(count, flags);
    xyz_ = array<float>(l.xyz);
    normals_ = array<float>(l.normals);
    labels_ = array<int32_t>(l.labels);
  }
  std::span<float> positions() { return xyz_; }
  std::span<float> normals() { return normals_; }
  std::span<int32_t> labels() { return labels_; }

 private:
  std::span<float> xyz_, normals_;
  std::span<int32_t> labels_;
};

class MeshOut : public OutFrame {
 public:
  // A mesh whose flags include SFC_HAS_VERTEX_LABELS is sent as a labeled mesh.
  MeshOut(const sfc_host* h, uint64_t vertices, uint64_t triangles, uint32_t flags)
      : OutFrame(h, (flags & SFC_HAS_VERTEX_LABELS) ? SFC_FRAME_LABELED_MESH : SFC_FRAME_MESH,
                 detail::checked(layout::mesh(vertices, triangles, flags)).total) {
    *header<sfc_mesh>() = {vertices, triangles, flags, 0};
    auto l = *layout::mesh(vertices, triangles, flags);
    xyz_ = array<float>(l.xyz);
    normals_ = array<float>(l.normals);
    indices_ = array<uint32_t>(l.indices);
    vertex_labels_ = array<int32_t>(l.vertex_labels);
    face_labels_ = array<int32_t>(l.face_labels);
  }
  std::span<float> positions() { return xyz_; }
  std::span<float> normals() { return normals_; }
  std::span<uint32_t> indices() { return indices_; }
  std::span<int32_t> vertex_labels() { return vertex_labels_; }
  std::span<int32_t> face_labels() { return face_labels_; }

 private:
  std::span<float> xyz_, normals_;
  std::span<uint32_t> indices_;
  std::span<int32_t> vertex_labels_, face_labels_;
};

class SuperquadricSetOut : public OutFrame {
 public:
  // flags: SFC_HAS_PART_DETAILS and/or SFC_HAS_MODEL_SUMMARY, for the arrays to fill as well.
  SuperquadricSetOut(const sfc_host* h, uint32_t count, uint32_t flags = 0)
      : OutFrame(h, SFC_FRAME_SUPERQUADRIC_SET, detail::checked(layout::superquadric_set(count, flags)).total) {
    *header<sfc_superquadric_set>() = {count, flags};
    const auto l = *layout::superquadric_set(count, flags);
    parts_ = array<sfc_superquadric_part>(l.parts);
    details_ = array<sfc_part_detail>(l.details);
    if (flags & SFC_HAS_MODEL_SUMMARY) {
      summary_ = array<sfc_model_summary>(l.summary).data();
      *summary_ = {};
      summary_->vehicle_frame.orientation[0] = 1.0;
    }
  }
  std::span<sfc_superquadric_part> parts() { return parts_; }
  std::span<sfc_part_detail> details() { return details_; }
  sfc_model_summary* summary() { return summary_; }

 private:
  std::span<sfc_superquadric_part> parts_;
  std::span<sfc_part_detail> details_;
  sfc_model_summary* summary_ = nullptr;
};

class EncodedReportOut : public OutFrame {
 public:
  EncodedReportOut(const sfc_host* h, std::string_view content_type, uint64_t size)
      : OutFrame(h, SFC_FRAME_ENCODED_REPORT, detail::checked(layout::encoded_report(size)).total) {
    auto* hdr = header<sfc_encoded_report>();
    detail::copy_string(hdr->content_type, sizeof hdr->content_type, content_type);
    hdr->size = size;
    data_ = array<uint8_t>(layout::encoded_report(size)->items);
  }
  std::span<uint8_t> data() { return data_; }

 private:
  std::span<uint8_t> data_;
};

class Signal1DOut : public OutFrame {
 public:
  Signal1DOut(const sfc_host* h, uint64_t count, double sample_rate_hz, std::string_view unit)
      : OutFrame(h, SFC_FRAME_SIGNAL_1D, detail::checked(layout::signal_1d(count)).total) {
    auto* hdr = header<sfc_signal_1d>();
    hdr->sample_rate_hz = sample_rate_hz;
    hdr->count = count;
    detail::copy_string(hdr->unit, sizeof hdr->unit, unit);
    samples_ = array<double>(layout::signal_1d(count)->items);
  }
  std::span<double> samples() { return samples_; }

 private:
  std::span<double> samples_;
};

class AlarmOut : public OutFrame {
 public:
  AlarmOut(const sfc_host* h, std::string_view kind, sfc_alarm_level level, double value, std::string_view unit,
           std::string_view message)
      : OutFrame(h, SFC_FRAME_ALARM, detail::checked(layout::alarm()).total) {
    auto* hdr = header<sfc_alarm>();
    detail::copy_string(hdr->kind, sizeof hdr->kind, kind);
    hdr->level = level;
    hdr->value = value;
    detail::copy_string(hdr->unit, sizeof hdr->unit, unit);
    hdr->location.orientation[0] = 1.0;
    detail::copy_string(hdr->message, sizeof hdr->message, message);
  }
  sfc_pose& location() { return header<sfc_alarm>()->location; }
};

// What a module sees of the host: emitting frames, logging, the stop request.
class Host {
 public:
  explicit Host(const sfc_host* h) : h_(h) {}
  const sfc_host* raw() const { return h_; }
  std::string_view brick_id() const { return h_->brick_id; }
  std::string_view module_name() const { return h_->module_name; }

  // Throws std::runtime_error when the host refuses the frame (a malformed payload).
  void emit(uint32_t output, OutFrame&& frame) {
    if (h_->emit(h_->context, output, frame.release()) != SFC_OK)
      throw std::runtime_error("host refused a frame on output " + std::to_string(output));
  }
  void emit(uint32_t output, OutFrame&& frame, const Frame& derived_from) {
    frame.derive_from(derived_from);
    emit(output, std::move(frame));
  }
  // Passes a received frame on unchanged (no copy: one more reference).
  void forward(uint32_t output, const Frame& frame) {
    h_->frame_retain(&frame.raw());
    if (h_->emit(h_->context, output, const_cast<sfc_frame*>(&frame.raw())) != SFC_OK)
      throw std::runtime_error("host refused a frame on output " + std::to_string(output));
  }

  RangeProfileOut make_range_profile(uint32_t columns, uint16_t bins, uint16_t no_measurement, uint32_t index) {
    return {h_, columns, bins, no_measurement, index};
  }
  RangeImageOut make_range_image(uint32_t w, uint32_t hgt, uint16_t bins, uint16_t no_measurement, bool poses) {
    return {h_, w, hgt, bins, no_measurement, poses};
  }
  PointCloudOut make_point_cloud(uint64_t count, uint32_t flags = 0) { return {h_, count, flags}; }
  MeshOut make_mesh(uint64_t vertices, uint64_t triangles, uint32_t flags = 0) {
    return {h_, vertices, triangles, flags};
  }
  SuperquadricSetOut make_superquadric_set(uint32_t count, uint32_t flags = 0) { return {h_, count, flags}; }
  EncodedReportOut make_encoded_report(std::string_view content_type, uint64_t size) {
    return {h_, content_type, size};
  }
  Signal1DOut make_signal_1d(uint64_t count, double rate_hz, std::string_view unit) {
    return {h_, count, rate_hz, unit};
  }
  AlarmOut make_alarm(std::string_view kind, sfc_alarm_level level, double value, std::string_view unit,
                      std::string_view message) {
    return {h_, kind, level, value, unit, message};
  }

  void log(sfc_log_level level, const std::string& message) const { h_->log(h_->context, level, message.c_str()); }
  void debug(const std::string& m) const { log(SFC_LOG_DEBUG, m); }
  void info(const std::string& m) const { log(SFC_LOG_INFO, m); }
  void warn(const std::string& m) const { log(SFC_LOG_WARN, m); }
  void error(const std::string& m) const { log(SFC_LOG_ERROR, m); }
  bool stop_requested() const { return h_->stop_requested(h_->context) != 0; }
  int64_t now_ns() const { return h_->now_ns(h_->context); }

 private:
  const sfc_host* h_;
};

// Base of a plugin's module class. Override start/stop for resources, tick() in a sensor,
// process() in a fusion or comms module.
class Module {
 public:
  explicit Module(Host& host) : host_(host) {}
  virtual ~Module() = default;
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  virtual void start() {}
  // Sensors: produce what is ready, return within the watchdog time; false = end of stream.
  virtual bool tick() { return false; }
  virtual void process(uint32_t /*input*/, const Frame& /*frame*/) {}
  virtual void stop() {}

 protected:
  Host& host() { return host_; }

 private:
  Host& host_;
};

namespace detail {

template <class M>
struct Adapter {
  struct Instance {
    explicit Instance(const sfc_host* h) : raw(h), host(h) {}
    const sfc_host* raw;
    Host host;
    std::unique_ptr<M> module;
  };

  template <class F>
  static sfc_status guard(const sfc_host* h, F&& f) noexcept {
    try {
      return f();
    } catch (const FatalError& e) {
      h->set_error(h->context, e.what());
      return SFC_FATAL;
    } catch (const std::exception& e) {
      h->set_error(h->context, e.what());
      return SFC_ERROR;
    } catch (...) {
      h->set_error(h->context, "unknown exception");
      return SFC_ERROR;
    }
  }

  static sfc_status create(const sfc_host* h, const char* config_json, void** out) noexcept {
    return guard(h, [&] {
      auto instance = std::make_unique<Instance>(h);
      const nlohmann::json config = nlohmann::json::parse(config_json ? config_json : "{}");
      instance->module = std::make_unique<M>(instance->host, config);
      *out = instance.release();
      return SFC_OK;
    });
  }
  static sfc_status start(void* p) noexcept {
    auto* i = static_cast<Instance*>(p);
    return guard(i->raw, [&] {
      i->module->start();
      return SFC_OK;
    });
  }
  static sfc_status process(void* p, uint32_t input, const sfc_frame* frame) noexcept {
    auto* i = static_cast<Instance*>(p);
    return guard(i->raw, [&] {
      if (input == SFC_TICK) return i->module->tick() ? SFC_OK : SFC_END_OF_STREAM;
      i->module->process(input, Frame::share(i->raw, frame));
      return SFC_OK;
    });
  }
  static sfc_status stop(void* p) noexcept {
    auto* i = static_cast<Instance*>(p);
    return guard(i->raw, [&] {
      i->module->stop();
      return SFC_OK;
    });
  }
  static void destroy(void* p) noexcept {
    auto* i = static_cast<Instance*>(p);
    guard(i->raw, [&] {
      i->module.reset();
      return SFC_OK;
    });
    delete i;
  }
};

struct Ports {
  const sfc_port* ports = nullptr;
  uint32_t count = 0;
  constexpr Ports() = default;
  template <size_t N>
  constexpr Ports(const sfc_port (&a)[N]) : ports(a), count(N) {}
};

template <class M>
constexpr sfc_plugin_descriptor make_descriptor(const char* name, const char* version, const char* description,
                                                sfc_kind kind, Ports inputs, Ports outputs, const char* schema) {
  return sfc_plugin_descriptor{sizeof(sfc_plugin_descriptor),
                               SFC_ABI_MAJOR,
                               SFC_ABI_MINOR,
                               name,
                               version,
                               description,
                               static_cast<uint32_t>(kind),
                               inputs.count,
                               inputs.ports,
                               outputs.count,
                               outputs.ports,
                               schema,
                               &Adapter<M>::create,
                               &Adapter<M>::start,
                               &Adapter<M>::process,
                               &Adapter<M>::stop,
                               &Adapter<M>::destroy};
}

}  // namespace detail

// Pass for a plugin with no inputs (a sensor) or no outputs (a pure sink).
inline constexpr detail::Ports no_ports{};

}  // namespace sfc

// Declares the plugin's descriptor: constant data, readable by the host without running code.
#define SFC_PLUGIN(ModuleClass, name, version, description, kind, inputs, outputs, schema)           \
  extern "C" SFC_PLUGIN_EXPORT constexpr sfc_plugin_descriptor sfc_plugin =                          \
      ::sfc::detail::make_descriptor<ModuleClass>(name, version, description, kind, inputs, outputs, \
                                                  schema)
