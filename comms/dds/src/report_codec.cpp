#include "report_codec.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <sstream>
#include <string>

#include <dds/ddsrt/md5.h>

namespace sfc::dds::detail {
namespace {

static_assert(std::endian::native == std::endian::little,
              "encode_report writes CDR_LE by copying native values: a big-endian host needs byte swaps there");

// Bytes of one part on the wire, whatever the XCDR version: label 4, codes 30, 2 padding (the
// residual's floats align to 4; every part starts 4-aligned), residual 16, point_count 4,
// primitive 4, seen_fraction 4, area_m2 4, prior_mask 4.
constexpr std::size_t kPartBytes = 72;

// Characters a C-string reader sees: the idlc path wrote c_str(), which ends at the first NUL.
std::size_t c_length(std::string_view s) {
  const void* nul = std::memchr(s.data(), '\0', s.size());
  return nul != nullptr ? static_cast<std::size_t>(static_cast<const char*>(nul) - s.data()) : s.size();
}

// Output for layout(): Count only advances, Write also stores. Offsets are relative to the body
// (XCDR alignment is relative to the byte after the encapsulation header).
struct Count {
  std::size_t pos = 0;
  void align(std::size_t n) { pos = (pos + n - 1) & ~(n - 1); }
  void bytes(const void*, std::size_t n, std::size_t alignment) {
    align(alignment);
    pos += n;
  }
};

struct Write {
  unsigned char* body;
  std::size_t pos = 0;
  void align(std::size_t n) {
    while ((pos & (n - 1)) != 0) body[pos++] = 0;
  }
  void bytes(const void* p, std::size_t n, std::size_t alignment) {
    align(alignment);
    if (n > 0) std::memcpy(body + pos, p, n);
    pos += n;
  }
};

template <class Out, class V>
void put(Out& out, V v) {
  out.bytes(&v, sizeof v, sizeof v);
}

template <class Out, class V, std::size_t N>
void put_array(Out& out, const std::array<V, N>& a) {
  out.bytes(a.data(), sizeof(V) * N, sizeof(V));
}

template <class Out>
void put_pose(Out& out, const idl::Pose& p) {
  put_array(out, p.position);
  put_array(out, p.orientation);
}

template <class Out>
void put_string(Out& out, std::string_view s) {
  const std::size_t n = c_length(s);
  put(out, static_cast<std::uint32_t>(n + 1));
  out.bytes(s.data(), n, 1);
  const char nul = '\0';
  out.bytes(&nul, 1, 1);
}

// The field order and types of sfc_report.idl's SuperquadricReport (XCDR1: 8-byte values align to 8).
template <class Out>
void layout(const idl::SuperquadricReport& r, std::uint32_t part_count, Out& out) {
  put_string(out, r.brick_id);
  put(out, r.sequence_number);
  put(out, r.scan_id);
  put(out, r.time_ns);
  put_string(out, r.pass.vehicle_id);
  put_string(out, r.pass.pass_id);
  put(out, r.pass.pass_index);
  put(out, r.pass.speed_m_per_s);
  put_pose(out, r.sensor_pose);
  put_array(out, r.quantization.origin);
  put_array(out, r.quantization.step);
  put(out, part_count);
  put(out, static_cast<std::uint32_t>(r.parts.size()));
  for (const auto& p : r.parts) {
    put(out, p.label);
    put_array(out, p.codes);
    put(out, p.residual.mean_m);
    put(out, p.residual.median_m);
    put(out, p.residual.p95_m);
    put(out, p.residual.inlier_fraction);
    put(out, p.point_count);
    put(out, static_cast<std::int32_t>(p.primitive));
    put(out, p.seen_fraction);
    put(out, p.area_m2);
    put(out, p.prior_mask);
  }
  put(out, r.unexplained_point_count);
  put(out, static_cast<std::uint32_t>(r.unexplained_points_draco.size()));
  out.bytes(r.unexplained_points_draco.data(), r.unexplained_points_draco.size(), 1);
  const idl::InspectionInfo& i = r.inspection;
  put(out, i.inspection_id);
  put(out, i.pass_count);
  put(out, static_cast<std::uint8_t>(i.final_model ? 1 : 0));
  put(out, i.coverage);
  put(out, i.registration_rms_m);
  put(out, i.seen_area_m2);
  put_pose(out, i.vehicle_frame);
}

std::size_t padded(std::size_t body) { return (body + 3) & ~std::size_t{3}; }

// Header for a CDR_LE body of `body` bytes padded to `padded(body)`: the pad count goes in the
// options' low 2 bits, as Cyclone writes it.
void put_header(unsigned char* out, std::size_t body) {
  out[0] = 0x00;
  out[1] = 0x01;   // CDR_LE
  out[2] = 0x00;
  out[3] = static_cast<unsigned char>(padded(body) - body);
}

std::uint16_t be16(const unsigned char* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

const char* encapsulation_name(std::uint16_t id) {
  switch (id) {
    case 0x0000: return "CDR_BE";
    case 0x0001: return "CDR_LE";
    case 0x0002: return "PL_CDR_BE";
    case 0x0003: return "PL_CDR_LE";
    case 0x0006: return "CDR2_BE";
    case 0x0007: return "CDR2_LE";
    case 0x0008: return "D_CDR2_BE";
    case 0x0009: return "D_CDR2_LE";
    case 0x000a: return "PL_CDR2_BE";
    case 0x000b: return "PL_CDR2_LE";
    default: return "unknown";
  }
}

constexpr const char* kValidEncapsulations =
    "encapsulation CDR_BE (0x0000), CDR_LE (0x0001), CDR2_BE (0x0006) or CDR2_LE (0x0007) of the @final "
    "SuperquadricReport";

// Reads one serialized sample with bounds checks; every failure throws MalformedSample naming
// the field, its offset from the sample's start and what would have been valid.
class SampleReader {
 public:
  SampleReader(const unsigned char* sample, std::size_t size) : sample_(sample), size_(size) {
    if (size < kEncapsulationSize) {
      std::ostringstream msg;
      msg << "SuperquadricReport sample of " << size
          << " bytes: shorter than the 4-byte encapsulation header. Violated constraint: " << kValidEncapsulations;
      throw idl::MalformedSample(msg.str());
    }
    const std::uint16_t id = be16(sample);
    if (id != kCdrLe && id != kCdrBe && id != kCdr2Le && id != kCdr2Be) {
      std::ostringstream msg;
      msg << "SuperquadricReport sample of " << size << " bytes: encapsulation 0x" << std::hex << id << std::dec
          << " (" << encapsulation_name(id) << ") is not handled. Violated constraint: " << kValidEncapsulations;
      throw idl::MalformedSample(msg.str());
    }
    swap_ = (id == kCdrBe || id == kCdr2Be);
    max_align_ = (id == kCdr2Le || id == kCdr2Be) ? 4 : 8;
    body_ = sample + kEncapsulationSize;
    // The padding Cyclone (and the XTypes spec) records in the options is not part of the body.
    const std::size_t pad = sample[3] & 3U;
    const std::size_t after_header = size - kEncapsulationSize;
    if (pad > after_header) {
      std::ostringstream msg;
      msg << "SuperquadricReport sample of " << size << " bytes: the encapsulation options claim " << pad
          << " padding bytes after a " << after_header << "-byte body. Violated constraint: padding <= body size";
      throw idl::MalformedSample(msg.str());
    }
    body_size_ = after_header - pad;
  }

  bool xcdr2() const { return max_align_ == 4; }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return pos_ <= body_size_ ? body_size_ - pos_ : 0; }

  // Names the sample in later messages once its key and sequence number are known.
  void identify(const std::string* brick_id, const std::uint64_t* seq) {
    brick_id_ = brick_id;
    seq_ = seq;
  }
  // Current element of parts, for field names in messages (-1: not in parts).
  void in_part(long index) { part_ = index; }

  void align(std::size_t n) {
    n = std::min(n, max_align_);
    pos_ = (pos_ + n - 1) & ~(n - 1);
  }

  template <class V>
  V get(const char* field) {
    align(sizeof(V));
    need(sizeof(V), field);
    V v;
    std::memcpy(&v, body_ + pos_, sizeof v);
    pos_ += sizeof v;
    return swap_ ? byteswap(v) : v;
  }

  template <class V, std::size_t N>
  void get_array(std::array<V, N>& a, const char* field) {
    align(sizeof(V));
    need(sizeof(V) * N, field);
    std::memcpy(a.data(), body_ + pos_, sizeof(V) * N);
    pos_ += sizeof(V) * N;
    if (swap_)
      for (auto& v : a) v = byteswap(v);
  }

  void get_pose(idl::Pose& into, const char* position_field, const char* orientation_field) {
    get_array(into.position, position_field);
    get_array(into.orientation, orientation_field);
  }

  // An IDL boolean: one octet, 0 or 1 (Cyclone's idlc reader drops a sample with any other value).
  bool get_boolean(const char* field) {
    const auto v = get<std::uint8_t>(field);
    if (v > 1) fail(field, pos_ - 1, std::to_string(v), "a boolean is 0 (false) or 1 (true)");
    return v == 1;
  }

  void get_string(std::string& into, const char* field) {
    const std::uint32_t length = get<std::uint32_t>(field);
    if (length == 0) fail(field, pos_ - 4, "string length 0", "length >= 1 (the terminating NUL is counted)");
    need(length, field);
    const char* chars = reinterpret_cast<const char*>(body_ + pos_);
    if (chars[length - 1] != '\0') fail(field, pos_, "no terminating NUL", "the last of its " + std::to_string(length) + " bytes is NUL");
    // What the idlc path delivered: the C string, up to the first NUL.
    into.assign(chars, strnlen(chars, length - 1));
    pos_ += length;
  }

  // A sequence length whose elements (each at least `element_bytes`) must fit in what is left.
  std::uint32_t get_length(const char* field, std::size_t element_bytes) {
    const std::uint32_t n = get<std::uint32_t>(field);
    if (element_bytes > 0 && n > remaining() / element_bytes) {
      std::ostringstream value;
      value << n << " (" << static_cast<unsigned long long>(n) * element_bytes << " bytes) with " << remaining()
            << " bytes left";
      fail(field, pos_ - 4, value.str(), "the elements fit in the sample");
    }
    return n;
  }

  void get_bytes(std::vector<std::uint8_t>& into, std::uint32_t n, const char* field) {
    need(n, field);
    into.assign(body_ + pos_, body_ + pos_ + n);
    pos_ += n;
  }

  [[noreturn]] void fail(const char* field, std::size_t body_offset, const std::string& value,
                         const std::string& constraint) const {
    std::ostringstream msg;
    msg << "SuperquadricReport ";
    if (brick_id_ != nullptr) msg << "'" << *brick_id_ << "' ";
    if (seq_ != nullptr) msg << "#" << *seq_ << " ";
    msg << "(" << (xcdr2() ? "XCDR2" : "XCDR1") << (swap_ ? " big-endian" : " little-endian") << " sample of "
        << size_ << " bytes): " << field_name(field) << " at offset " << body_offset + kEncapsulationSize << ": "
        << value << ". Violated constraint: " << constraint;
    throw idl::MalformedSample(msg.str());
  }

 private:
  template <class V>
  static V byteswap(V v) {
    if constexpr (sizeof(V) == 1) {
      return v;
    } else {
      unsigned char b[sizeof(V)];
      std::memcpy(b, &v, sizeof v);
      std::reverse(b, b + sizeof v);
      std::memcpy(&v, b, sizeof v);
      return v;
    }
  }

  void need(std::size_t n, const char* field) const {
    if (pos_ > body_size_ || body_size_ - pos_ < n) {
      std::ostringstream value;
      value << "needs " << n << " bytes, " << remaining() << " left";
      fail(field, pos_, value.str(), "a complete sample (truncated?)");
    }
  }

  std::string field_name(const char* field) const {
    if (part_ < 0) return field;
    return "parts[" + std::to_string(part_) + "]." + field;
  }

  const unsigned char* sample_;
  std::size_t size_;
  const unsigned char* body_ = nullptr;
  std::size_t body_size_ = 0;
  std::size_t pos_ = 0;
  bool swap_ = false;
  std::size_t max_align_ = 8;
  const std::string* brick_id_ = nullptr;
  const std::uint64_t* seq_ = nullptr;
  long part_ = -1;
};

}  // namespace

std::size_t encoded_report_size(const idl::SuperquadricReport& report) {
  Count count;
  layout(report, 0, count);
  return kEncapsulationSize + padded(count.pos);
}

void encode_report(const idl::SuperquadricReport& report, std::uint32_t part_count, unsigned char* out) {
  Write write{out + kEncapsulationSize};
  layout(report, part_count, write);
  const std::size_t body = write.pos;
  write.align(4);   // zero padding up to a multiple of 4
  put_header(out, body);
}

std::size_t encoded_report_key_size(std::string_view brick_id) {
  return kEncapsulationSize + padded(4 + c_length(brick_id) + 1);
}

void encode_report_key(std::string_view brick_id, unsigned char* out) {
  Write write{out + kEncapsulationSize};
  put_string(write, brick_id);
  const std::size_t body = write.pos;
  write.align(4);
  put_header(out, body);
}

KeyLocation find_report_key(const unsigned char* sample, std::size_t size) {
  KeyLocation key;
  if (size < kEncapsulationSize + 4) return key;
  const std::uint16_t id = be16(sample);
  if (id != kCdrLe && id != kCdrBe && id != kCdr2Le && id != kCdr2Be) return key;
  const std::size_t body_size = size - kEncapsulationSize - (sample[3] & 3U);
  if (body_size < 4) return key;
  std::uint32_t length;
  std::memcpy(&length, sample + kEncapsulationSize, 4);
  if (id == kCdrBe || id == kCdr2Be) length = __builtin_bswap32(length);
  if (length == 0 || length > body_size - 4) return key;
  const std::uint32_t offset = kEncapsulationSize + 4;
  if (sample[offset + length - 1] != 0) return key;
  key.valid = true;
  key.offset = offset;
  key.length = length;
  return key;
}

void decode_report(const unsigned char* sample, std::size_t size, idl::SuperquadricReport& r) {
  SampleReader in(sample, size);
  in.get_string(r.brick_id, "brick_id");
  in.identify(&r.brick_id, nullptr);
  r.sequence_number = in.get<std::uint64_t>("sequence_number");
  in.identify(&r.brick_id, &r.sequence_number);
  r.scan_id = in.get<std::uint64_t>("scan_id");
  r.time_ns = in.get<std::int64_t>("time_ns");
  in.get_string(r.pass.vehicle_id, "pass.vehicle_id");
  in.get_string(r.pass.pass_id, "pass.pass_id");
  r.pass.pass_index = in.get<std::uint32_t>("pass.pass_index");
  r.pass.speed_m_per_s = in.get<float>("pass.speed_m_per_s");
  in.get_pose(r.sensor_pose, "sensor_pose.position", "sensor_pose.orientation");
  in.get_array(r.quantization.origin, "quantization.origin");
  in.get_array(r.quantization.step, "quantization.step");
  const std::uint32_t part_count = in.get<std::uint32_t>("part_count");
  // XCDR2 puts a DHEADER (the byte size of what follows) before a sequence of structs.
  std::size_t parts_end = 0;
  if (in.xcdr2()) {
    const std::uint32_t dheader = in.get<std::uint32_t>("DHEADER(parts)");
    if (dheader > in.remaining())
      in.fail("DHEADER(parts)", in.pos() - 4, std::to_string(dheader) + " bytes with " + std::to_string(in.remaining()) + " left",
              "the sequence fits in the sample");
    parts_end = in.pos() + dheader;
  }
  const std::uint32_t n_parts = in.get_length("length(parts)", kPartBytes);
  r.parts.resize(n_parts);
  for (std::uint32_t i = 0; i < n_parts; ++i) {
    in.in_part(static_cast<long>(i));
    auto& p = r.parts[i];
    p.label = in.get<std::uint32_t>("label");
    in.get_array(p.codes, "codes");
    p.residual.mean_m = in.get<float>("residual.mean_m");
    p.residual.median_m = in.get<float>("residual.median_m");
    p.residual.p95_m = in.get<float>("residual.p95_m");
    p.residual.inlier_fraction = in.get<float>("residual.inlier_fraction");
    p.point_count = in.get<std::uint32_t>("point_count");
    p.primitive = static_cast<idl::PartPrimitive>(in.get<std::int32_t>("primitive"));   // range: idl::validate
    p.seen_fraction = in.get<float>("seen_fraction");
    p.area_m2 = in.get<float>("area_m2");
    p.prior_mask = in.get<std::uint32_t>("prior_mask");
  }
  in.in_part(-1);
  if (in.xcdr2() && in.pos() != parts_end)
    in.fail("DHEADER(parts)", parts_end, "says the sequence ends here, its " + std::to_string(n_parts) + " parts end at offset " +
                                             std::to_string(in.pos() + kEncapsulationSize),
            "DHEADER == bytes of length(parts) and the parts");
  r.unexplained_point_count = in.get<std::uint32_t>("unexplained_point_count");
  const std::uint32_t n_bytes = in.get_length("length(unexplained_points_draco)", 1);
  in.get_bytes(r.unexplained_points_draco, n_bytes, "unexplained_points_draco");
  idl::InspectionInfo& i = r.inspection;
  i.inspection_id = in.get<std::uint64_t>("inspection.inspection_id");
  i.pass_count = in.get<std::uint32_t>("inspection.pass_count");
  i.final_model = in.get_boolean("inspection.final_model");
  i.coverage = in.get<float>("inspection.coverage");
  i.registration_rms_m = in.get<float>("inspection.registration_rms_m");
  i.seen_area_m2 = in.get<float>("inspection.seen_area_m2");
  in.get_pose(i.vehicle_frame, "inspection.vehicle_frame.position", "inspection.vehicle_frame.orientation");
  if (part_count != r.parts.size()) {
    // Worded as idl::from_wire words it for the idlc path.
    std::ostringstream msg;
    msg << "SuperquadricReport '" << r.brick_id << "' #" << r.sequence_number << ": part_count = " << part_count
        << " but the sample carries " << r.parts.size() << " parts. Violated constraint: part_count == length(parts)";
    throw idl::MalformedSample(msg.str());
  }
}

bool decode_report_key(const unsigned char* sample, std::size_t size, std::string& brick_id) {
  const KeyLocation key = find_report_key(sample, size);
  if (!key.valid) return false;
  const char* chars = reinterpret_cast<const char*>(sample + key.offset);
  brick_id.assign(chars, strnlen(chars, key.length - 1));
  return true;
}

void report_keyhash(const unsigned char* key, std::uint32_t length, bool force_md5, unsigned char out[16]) {
  const unsigned char be_length[4] = {static_cast<unsigned char>(length >> 24), static_cast<unsigned char>(length >> 16),
                                      static_cast<unsigned char>(length >> 8), static_cast<unsigned char>(length)};
  if (!force_md5 && 4 + std::size_t{length} <= 16) {
    // Cyclone 0.10 sends a key that happens to fit as is, zero-padded (the spec would MD5 any key
    // of a type whose key can exceed 16 bytes); we match what Cyclone does.
    std::memset(out, 0, 16);
    std::memcpy(out, be_length, 4);
    if (length > 0) std::memcpy(out + 4, key, length);
    return;
  }
  ddsrt_md5_state_t md5;
  ddsrt_md5_init(&md5);
  ddsrt_md5_append(&md5, be_length, 4);
  ddsrt_md5_append(&md5, key, length);
  ddsrt_md5_finish(&md5, out);
}

}  // namespace sfc::dds::detail
