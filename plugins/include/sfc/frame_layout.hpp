// Byte layout of every frame payload type, computed from its fixed header.
//
// One definition serves the plugin writing a payload, the plugin reading it, and the host checking
// an emitted frame before it is queued, so a payload is never read past its end. Sizes are
// computed with overflow checks: a header claiming 2^60 points yields no layout rather than a wrap.
//
//   auto l = sfc::layout::point_cloud(n, SFC_HAS_NORMALS);
//   float* xyz = reinterpret_cast<float*>(static_cast<char*>(payload) + l->xyz.offset);
#pragma once

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "sfc/frames.h"

namespace sfc::layout {

struct Range {
  uint64_t offset = 0;
  uint64_t bytes = 0;
};

namespace detail {
// Appends an array of count elements of elem_size bytes at the next 8-byte boundary.
inline bool append(uint64_t& end, Range& r, uint64_t count, uint64_t elem_size) {
  constexpr uint64_t limit = uint64_t{1} << 40;  // 1 TiB: beyond any frame a brick makes
  if (count > limit / (elem_size ? elem_size : 1)) return false;
  r.offset = sfc_payload_align(end);
  r.bytes = count * elem_size;
  end = r.offset + r.bytes;
  return end <= limit;
}
}  // namespace detail

struct RangeProfile {
  Range range;
  uint64_t total;
};
inline std::optional<RangeProfile> range_profile(uint32_t columns) {
  RangeProfile l{};
  uint64_t end = sizeof(sfc_range_profile);
  if (!detail::append(end, l.range, columns, sizeof(uint16_t))) return std::nullopt;
  l.total = end;
  return l;
}

struct RangeImage {
  Range range, poses;
  uint64_t total;
};
inline std::optional<RangeImage> range_image(uint32_t width, uint32_t height, bool poses) {
  RangeImage l{};
  uint64_t end = sizeof(sfc_range_image);
  if (!detail::append(end, l.range, uint64_t{width} * height, sizeof(uint16_t))) return std::nullopt;
  if (!detail::append(end, l.poses, poses ? height : 0, sizeof(sfc_pose))) return std::nullopt;
  l.total = end;
  return l;
}

struct PointCloud {
  Range xyz, normals, labels;
  uint64_t total;
};
inline std::optional<PointCloud> point_cloud(uint64_t count, uint32_t flags) {
  PointCloud l{};
  uint64_t end = sizeof(sfc_point_cloud);
  if (!detail::append(end, l.xyz, count, 3 * sizeof(float))) return std::nullopt;
  if (!detail::append(end, l.normals, (flags & SFC_HAS_NORMALS) ? count : 0, 3 * sizeof(float)))
    return std::nullopt;
  if (!detail::append(end, l.labels, (flags & SFC_HAS_VERTEX_LABELS) ? count : 0, sizeof(int32_t)))
    return std::nullopt;
  l.total = end;
  return l;
}

struct Mesh {
  Range xyz, normals, indices, vertex_labels, face_labels;
  uint64_t total;
};
inline std::optional<Mesh> mesh(uint64_t vertices, uint64_t triangles, uint32_t flags) {
  Mesh l{};
  uint64_t end = sizeof(sfc_mesh);
  bool ok = detail::append(end, l.xyz, vertices, 3 * sizeof(float)) &&
            detail::append(end, l.normals, (flags & SFC_HAS_NORMALS) ? vertices : 0, 3 * sizeof(float)) &&
            detail::append(end, l.indices, triangles, 3 * sizeof(uint32_t)) &&
            detail::append(end, l.vertex_labels, (flags & SFC_HAS_VERTEX_LABELS) ? vertices : 0,
                           sizeof(int32_t)) &&
            detail::append(end, l.face_labels, (flags & SFC_HAS_FACE_LABELS) ? triangles : 0,
                           sizeof(int32_t));
  if (!ok) return std::nullopt;
  l.total = end;
  return l;
}

struct Array {
  Range items;
  uint64_t total;
};
template <class Header, class Item>
inline std::optional<Array> array_after(uint64_t count) {
  Array l{};
  uint64_t end = sizeof(Header);
  if (!detail::append(end, l.items, count, sizeof(Item))) return std::nullopt;
  l.total = end;
  return l;
}
struct SuperquadricSet {
  Range parts, details, summary;
  uint64_t total;
};
inline std::optional<SuperquadricSet> superquadric_set(uint32_t count, uint32_t flags = 0) {
  SuperquadricSet l{};
  uint64_t end = sizeof(sfc_superquadric_set);
  bool ok = detail::append(end, l.parts, count, sizeof(sfc_superquadric_part)) &&
            detail::append(end, l.details, (flags & SFC_HAS_PART_DETAILS) ? count : 0, sizeof(sfc_part_detail)) &&
            detail::append(end, l.summary, (flags & SFC_HAS_MODEL_SUMMARY) ? 1 : 0, sizeof(sfc_model_summary));
  if (!ok) return std::nullopt;
  l.total = end;
  return l;
}
inline std::optional<Array> encoded_report(uint64_t size) { return array_after<sfc_encoded_report, uint8_t>(size); }
inline std::optional<Array> signal_1d(uint64_t count) { return array_after<sfc_signal_1d, double>(count); }
inline std::optional<Array> health(uint32_t count) { return array_after<sfc_health, sfc_module_health>(count); }
inline std::optional<Array> alarm() { return array_after<sfc_alarm, uint8_t>(0); }

// The payload size a frame of this type needs according to its own header, or nullopt with
// *why set when the header is unreadable or describes an impossible size.
inline std::optional<uint64_t> required_size(uint32_t type, const void* payload, uint64_t size,
                                             std::string* why) {
  auto fail = [&](const char* what) -> std::optional<uint64_t> {
    if (why) *why = what;
    return std::nullopt;
  };
  auto header = [&](auto tag) -> std::optional<decltype(tag)> {
    if (size < sizeof(tag) || payload == nullptr) return std::nullopt;
    std::memcpy(&tag, payload, sizeof(tag));
    return tag;
  };
  auto total = [&](const auto& l) -> std::optional<uint64_t> {
    if (!l) return fail("counts in the payload header overflow any valid size");
    return l->total;
  };
  switch (type) {
    case SFC_FRAME_RANGE_PROFILE:
      if (auto h = header(sfc_range_profile{})) return total(range_profile(h->columns));
      break;
    case SFC_FRAME_RANGE_IMAGE:
      if (auto h = header(sfc_range_image{})) return total(range_image(h->width, h->height, h->has_profile_poses));
      break;
    case SFC_FRAME_POINT_CLOUD:
      if (auto h = header(sfc_point_cloud{})) return total(point_cloud(h->count, h->flags));
      break;
    case SFC_FRAME_MESH:
    case SFC_FRAME_LABELED_MESH:
      if (auto h = header(sfc_mesh{})) {
        if (type == SFC_FRAME_LABELED_MESH && !(h->flags & SFC_HAS_VERTEX_LABELS))
          return fail("a labeled mesh needs the SFC_HAS_VERTEX_LABELS flag");
        return total(mesh(h->vertex_count, h->triangle_count, h->flags));
      }
      break;
    case SFC_FRAME_SUPERQUADRIC_SET:
      if (auto h = header(sfc_superquadric_set{})) return total(superquadric_set(h->count, h->flags));
      break;
    case SFC_FRAME_ENCODED_REPORT:
      if (auto h = header(sfc_encoded_report{})) return total(encoded_report(h->size));
      break;
    case SFC_FRAME_SIGNAL_1D:
      if (auto h = header(sfc_signal_1d{})) return total(signal_1d(h->count));
      break;
    case SFC_FRAME_HEALTH:
      if (auto h = header(sfc_health{})) return total(health(h->count));
      break;
    case SFC_FRAME_ALARM:
      if (header(sfc_alarm{})) return total(alarm());
      break;
    default:
      return fail("unknown frame type");
  }
  return fail("payload is smaller than its type's fixed header");
}

inline const char* type_name(uint32_t type) {
  switch (type) {
    case SFC_FRAME_ANY: return "any";
    case SFC_FRAME_RANGE_PROFILE: return "range_profile";
    case SFC_FRAME_RANGE_IMAGE: return "range_image";
    case SFC_FRAME_POINT_CLOUD: return "point_cloud";
    case SFC_FRAME_MESH: return "mesh";
    case SFC_FRAME_LABELED_MESH: return "labeled_mesh";
    case SFC_FRAME_SUPERQUADRIC_SET: return "superquadric_set";
    case SFC_FRAME_ENCODED_REPORT: return "encoded_report";
    case SFC_FRAME_SIGNAL_1D: return "signal_1d";
    case SFC_FRAME_HEALTH: return "health";
    case SFC_FRAME_ALARM: return "alarm";
    default: return "unknown";
  }
}

}  // namespace sfc::layout
