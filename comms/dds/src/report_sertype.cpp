#include "report_sertype.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include <dds/ddsi/ddsi_typelib.h>
#include <dds/ddsi/q_radmin.h>
#include <dds/ddsrt/heap.h>
#include <dds/ddsrt/mh3.h>

#include "sfc/dds/endpoint.hpp"
#include "sfc/idl/validation.hpp"

namespace sfc::dds::detail {
namespace {

using Report = idl::SuperquadricReport;
using Traits = idl::TopicTraits<Report>;

struct ReportSertype {
  ddsi_sertype c;   // first: Cyclone casts between the two
};

std::size_t align4(std::size_t n) { return (n + 3) & ~std::size_t{3}; }

// One allocation: the struct and the bytes (rounded up to 4 and zero-filled, since to_ser may be
// asked for up to the next multiple of 4 of a foreign sample's size).
ReportSerdata* allocate(const ddsi_sertype* type, ddsi_serdata_kind kind, std::size_t size) {
  if (size > UINT32_MAX - 4) return nullptr;
  void* memory = std::malloc(sizeof(ReportSerdata) + align4(size));
  if (memory == nullptr) return nullptr;
  auto* d = static_cast<ReportSerdata*>(memory);
  ddsi_serdata_init(&d->c, type, kind);
  d->size = static_cast<std::uint32_t>(size);
  d->key = KeyLocation{};
  std::memset(d->bytes() + size, 0, align4(size) - size);
  return d;
}

// Instances are told apart by brick_id's serialized bytes; the 32-bit hash picks the bucket.
ddsi_serdata* finish(ReportSerdata* d, std::uint32_t basehash) {
  d->key = find_report_key(d->bytes(), d->size);
  d->c.hash = d->key.valid ? ddsrt_mh3(d->bytes() + d->key.offset, d->key.length, basehash) : basehash;
  return &d->c;
}

const ReportSerdata& as_report(const ddsi_serdata* d) { return *reinterpret_cast<const ReportSerdata*>(d); }

// --- serdata ops ---

bool serdata_eqkey(const ddsi_serdata* a, const ddsi_serdata* b) {
  // The key-to-instance map is shared by all types; only compare with our own kind.
  if (a->ops != b->ops) return false;
  const ReportSerdata& x = as_report(a);
  const ReportSerdata& y = as_report(b);
  if (x.key.valid != y.key.valid) return false;
  if (!x.key.valid) return true;   // every sample without a readable key is one instance
  return x.key.length == y.key.length &&
         std::memcmp(x.bytes() + x.key.offset, y.bytes() + y.key.offset, x.key.length) == 0;
}

std::uint32_t serdata_get_size(const ddsi_serdata* d) { return as_report(d).size; }

ddsi_serdata* serdata_from_ser(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* fragchain,
                               std::size_t size) {
  ReportSerdata* d = allocate(type, kind, size);
  if (d == nullptr) return nullptr;
  // Fragments are byte ranges [min, maxp1) of the sample, in order, possibly overlapping: copy
  // each one's new bytes once.
  std::uint32_t off = 0;
  for (const nn_rdata* f = fragchain; f != nullptr; f = f->nextfrag) {
    if (f->maxp1 > off && f->min <= off) {
      const unsigned char* payload = NN_RMSG_PAYLOADOFF(f->rmsg, NN_RDATA_PAYLOAD_OFF(f));
      const std::uint32_t end = std::min<std::uint32_t>(f->maxp1, static_cast<std::uint32_t>(size));
      std::memcpy(d->bytes() + off, payload + (off - f->min), end - off);
      off = end;
    }
  }
  if (off < size) std::memset(d->bytes() + off, 0, size - off);   // not expected: Cyclone passes complete chains
  return finish(d, type->serdata_basehash);
}

ddsi_serdata* serdata_from_ser_iov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                                   const ddsrt_iovec_t* iov, std::size_t size) {
  ReportSerdata* d = allocate(type, kind, size);
  if (d == nullptr) return nullptr;
  std::size_t off = 0;
  for (ddsrt_msg_iovlen_t i = 0; i < niov && off < size; ++i) {
    const std::size_t n = std::min<std::size_t>(iov[i].iov_len, size - off);
    std::memcpy(d->bytes() + off, iov[i].iov_base, n);
    off += n;
  }
  if (off < size) std::memset(d->bytes() + off, 0, size - off);
  return finish(d, type->serdata_basehash);
}

// brick_id is unbounded, so a key hash is an MD5 that cannot be turned back into a key.
ddsi_serdata* serdata_from_keyhash(const ddsi_sertype*, const ddsi_keyhash*) { return nullptr; }

ddsi_serdata* serdata_from_sample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  const Report& r = *static_cast<const Report*>(sample);
  try {
    if (kind == SDK_DATA) {
      ReportSerdata* d = allocate(type, kind, encoded_report_size(r));
      if (d == nullptr) return nullptr;
      encode_report(r, static_cast<std::uint32_t>(r.parts.size()), d->bytes());
      return finish(d, type->serdata_basehash);
    }
    // dispose / unregister: the key only
    ReportSerdata* d = allocate(type, kind, encoded_report_key_size(r.brick_id));
    if (d == nullptr) return nullptr;
    encode_report_key(r.brick_id, d->bytes());
    return finish(d, type->serdata_basehash);
  } catch (...) {   // Cyclone's thread must not unwind
    return nullptr;
  }
}

void serdata_to_ser(const ddsi_serdata* d, std::size_t off, std::size_t sz, void* buf) {
  std::memcpy(buf, as_report(d).bytes() + off, sz);
}

ddsi_serdata* serdata_to_ser_ref(const ddsi_serdata* d, std::size_t off, std::size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = const_cast<unsigned char*>(as_report(d).bytes() + off);
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void serdata_to_ser_unref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool serdata_to_sample(const ddsi_serdata* d, void* sample, void**, void*) {
  const ReportSerdata& s = as_report(d);
  auto& r = *static_cast<Report*>(sample);
  try {
    if (d->kind != SDK_DATA) return decode_report_key(s.bytes(), s.size, r.brick_id);
    decode_report(s.bytes(), s.size, r);
    return true;
  } catch (...) {
    return false;
  }
}

// The key-only copy Cyclone keeps per instance: the header, brick_id's length and its bytes as received.
ddsi_serdata* serdata_to_untyped(const ddsi_serdata* d) {
  const ReportSerdata& s = as_report(d);
  const std::size_t body = s.key.valid ? 4 + s.key.length : 0;
  ReportSerdata* u = allocate(d->type, SDK_KEY, kEncapsulationSize + align4(body));
  if (u == nullptr) return nullptr;
  unsigned char* b = u->bytes();
  b[0] = 0x00;
  b[1] = 0x01;   // CDR_LE
  b[2] = 0x00;
  b[3] = static_cast<unsigned char>(align4(body) - body);
  if (s.key.valid) {
    std::memcpy(b + kEncapsulationSize, &s.key.length, 4);
    std::memcpy(b + kEncapsulationSize + 4, s.bytes() + s.key.offset, s.key.length);
    std::memset(b + kEncapsulationSize + body, 0, align4(body) - body);
    u->key = KeyLocation{true, static_cast<std::uint32_t>(kEncapsulationSize + 4), s.key.length};
  }
  u->c.type = nullptr;
  u->c.hash = d->hash;
  u->c.timestamp.v = INT64_MIN;
  return &u->c;
}

bool serdata_untyped_to_sample(const ddsi_sertype*, const ddsi_serdata* d, void* sample, void**, void*) {
  const ReportSerdata& s = as_report(d);
  auto& r = *static_cast<Report*>(sample);
  try {
    r = Report{};
    if (s.key.valid) decode_report_key(s.bytes(), s.size, r.brick_id);
    return true;
  } catch (...) {
    return false;
  }
}

void serdata_free(ddsi_serdata* d) { std::free(d); }

std::size_t serdata_print(const ddsi_sertype*, const ddsi_serdata* d, char* buf, std::size_t size) {
  const ReportSerdata& s = as_report(d);
  std::string brick_id;
  if (!s.key.valid || !decode_report_key(s.bytes(), s.size, brick_id)) brick_id = "<unreadable>";
  const int n = std::snprintf(buf, size, "{brick_id=\"%s\",...(%u bytes)}", brick_id.c_str(), s.size);
  return n < 0 ? 0 : static_cast<std::size_t>(n);
}

void serdata_get_keyhash(const ddsi_serdata* d, ddsi_keyhash* buf, bool force_md5) {
  const ReportSerdata& s = as_report(d);
  if (s.key.valid) report_keyhash(s.bytes() + s.key.offset, s.key.length, force_md5, buf->value);
  else report_keyhash(nullptr, 0, force_md5, buf->value);
}

// --- sertype ops ---

void sertype_free(ddsi_sertype* type) {
  ddsi_sertype_fini(type);
  delete reinterpret_cast<ReportSertype*>(type);
}

void sertype_zero_samples(const ddsi_sertype*, void* samples, std::size_t count) {
  auto* r = static_cast<Report*>(samples);
  for (std::size_t i = 0; i < count; ++i) r[i] = Report{};
}

// Arrays of C++ values for Cyclone's own loaned-sample buffers (dds_read/dds_take without
// buffers); sfc::dds itself takes serdata.
void sertype_realloc_samples(void** ptrs, const ddsi_sertype*, void* old, std::size_t oldcount, std::size_t count) {
  auto* fresh = static_cast<Report*>(dds_alloc(count * sizeof(Report)));
  auto* previous = static_cast<Report*>(old);
  for (std::size_t i = 0; i < count; ++i) {
    if (i < oldcount) new (&fresh[i]) Report(std::move(previous[i]));
    else new (&fresh[i]) Report();
  }
  for (std::size_t i = 0; i < oldcount; ++i) previous[i].~Report();
  dds_free(old);
  if (ptrs != nullptr)
    for (std::size_t i = 0; i < count; ++i) ptrs[i] = &fresh[i];
}

void sertype_free_samples(const ddsi_sertype*, void** ptrs, std::size_t count, dds_free_op_t op) {
  if (count == 0 || ptrs == nullptr) return;
  if ((op & DDS_FREE_ALL_BIT) != 0) {
    for (std::size_t i = 0; i < count; ++i) static_cast<Report*>(ptrs[i])->~Report();
    dds_free(ptrs[0]);
  } else if ((op & DDS_FREE_CONTENTS_BIT) != 0) {
    for (std::size_t i = 0; i < count; ++i) *static_cast<Report*>(ptrs[i]) = Report{};
  }
}

// Called only for sertypes with the same ops and type name: they are all the same sertype.
bool sertype_equal(const ddsi_sertype*, const ddsi_sertype*) { return true; }
std::uint32_t sertype_hash(const ddsi_sertype*) { return 0; }

// XTypes type information: the idlc descriptor's, so that discovery sees exactly the type idlc
// declares (same type identifiers; remote Cyclone endpoints match on them) and type lookup
// requests get its type objects. Returned objects are Cyclone's to free, as for its own sertype.
ddsi_sertype_cdr_data descriptor_bytes(const dds_type_meta_ser& meta) { return {meta.sz, meta.data}; }

ddsi_typeinfo_t* sertype_typeinfo(const ddsi_sertype*) {
  const ddsi_sertype_cdr_data ser = descriptor_bytes(Traits::descriptor()->type_information);
  return ddsi_typeinfo_deser(&ser);
}

ddsi_typemap_t* sertype_typemap(const ddsi_sertype*) {
  const ddsi_sertype_cdr_data ser = descriptor_bytes(Traits::descriptor()->type_mapping);
  return ddsi_typemap_deser(&ser);
}

ddsi_typeid_t* sertype_typeid(const ddsi_sertype* type, ddsi_typeid_kind_t kind) {
  ddsi_typeinfo_t* info = sertype_typeinfo(type);
  if (info == nullptr) return nullptr;
  ddsi_typeid_t* id = ddsi_typeinfo_typeid(info, kind);
  ddsi_typeinfo_fini(info);
  ddsrt_free(info);
  return id;
}

std::size_t sertype_get_serialized_size(const ddsi_sertype*, const void* sample) {
  try {
    return encoded_report_size(*static_cast<const Report*>(sample));
  } catch (...) {
    return SIZE_MAX;
  }
}

bool sertype_serialize_into(const ddsi_sertype*, const void* sample, void* dst, std::size_t dst_size) {
  const Report& r = *static_cast<const Report*>(sample);
  if (encoded_report_size(r) > dst_size) return false;
  encode_report(r, static_cast<std::uint32_t>(r.parts.size()), static_cast<unsigned char*>(dst));
  return true;
}

ddsi_serdata_ops make_serdata_ops() {
  ddsi_serdata_ops ops{};
  ops.eqkey = serdata_eqkey;
  ops.get_size = serdata_get_size;
  ops.from_ser = serdata_from_ser;
  ops.from_ser_iov = serdata_from_ser_iov;
  ops.from_keyhash = serdata_from_keyhash;
  ops.from_sample = serdata_from_sample;
  ops.to_ser = serdata_to_ser;
  ops.to_ser_ref = serdata_to_ser_ref;
  ops.to_ser_unref = serdata_to_ser_unref;
  ops.to_sample = serdata_to_sample;
  ops.to_untyped = serdata_to_untyped;
  ops.untyped_to_sample = serdata_untyped_to_sample;
  ops.free = serdata_free;
  ops.print = serdata_print;
  ops.get_keyhash = serdata_get_keyhash;
  return ops;   // the shared-memory (Iceoryx) entries stay null: no zero-copy for this type
}

ddsi_sertype_ops make_sertype_ops() {
  ddsi_sertype_ops ops{};
  ops.version = ddsi_sertype_v0;
  ops.arg = nullptr;
  ops.free = sertype_free;
  ops.zero_samples = sertype_zero_samples;
  ops.realloc_samples = sertype_realloc_samples;
  ops.free_samples = sertype_free_samples;
  ops.equal = sertype_equal;
  ops.hash = sertype_hash;
  ops.type_id = sertype_typeid;
  ops.type_map = sertype_typemap;
  ops.type_info = sertype_typeinfo;
  ops.derive_sertype = nullptr;   // one data representation written (XCDR1): no derived sertypes
  ops.get_serialized_size = sertype_get_serialized_size;
  ops.serialize_into = sertype_serialize_into;
  return ops;
}

const ddsi_serdata_ops kSerdataOps = make_serdata_ops();
const ddsi_sertype_ops kSertypeOps = make_sertype_ops();

bool env_disables_sertype() {
  const char* v = std::getenv("SFC_DDS_REPORT_SERTYPE");
  return v != nullptr && (std::strcmp(v, "0") == 0 || std::strcmp(v, "off") == 0 || std::strcmp(v, "idlc") == 0);
}

}  // namespace

const ddsi_serdata_ops& report_serdata_ops() { return kSerdataOps; }
const ddsi_sertype_ops& report_sertype_ops() { return kSertypeOps; }

ddsi_sertype* new_report_sertype() {
  auto* st = new ReportSertype{};
  ddsi_sertype_init_flags(&st->c, Traits::descriptor()->m_typename, &kSertypeOps, &kSerdataOps, 0);
  // As the idlc type (no restriction in the IDL): topics of one name must agree on the QoS, and
  // Cyclone defaults a topic's data representation from this. Writers default to XCDR1, which
  // is what from_sample writes; the receive side reads both.
  st->c.allowed_data_representation = DDS_DATA_REPRESENTATION_RESTRICT_DEFAULT;
  return &st->c;
}

void delete_report_sertype(ddsi_sertype* sertype) { sertype_free(sertype); }

ddsi_serdata* report_serdata_from_bytes(const ddsi_sertype* sertype, ddsi_serdata_kind kind, const unsigned char* bytes,
                                        std::size_t size) {
  const ddsrt_iovec_t iov{const_cast<unsigned char*>(bytes), static_cast<ddsrt_iov_len_t>(size)};
  return serdata_from_ser_iov(sertype, kind, 1, &iov, size);
}

// --- the entry points endpoint.hpp declares ---

bool report_sertype_enabled() {
  static const bool enabled = !env_disables_sertype();
  return enabled;
}

dds_entity_t create_report_topic(dds_entity_t participant, const char* name, const ddsi_sertype** used) {
  ddsi_sertype* sertype = new_report_sertype();
  const dds_entity_t topic = dds_create_topic_sertype(participant, name, &sertype, nullptr, nullptr, nullptr);
  // On failure the sertype is not freed here: Cyclone drops its reference itself on some of its
  // error paths (after registering it) and not on others, so freeing could be a double free; a
  // few hundred bytes lost once, with the error thrown, are the lesser evil.
  check(topic, "dds_create_topic_sertype",
        std::string("topic '") + name + "', type '" + Traits::descriptor()->m_typename + "' (sfc_dds's own sertype)");
  *used = sertype;   // this domain's instance of it, which may be one created earlier
  return topic;
}

bool is_report_serdata(const ddsi_serdata& serdata) { return serdata.ops == &kSerdataOps; }

void read_report(const ddsi_serdata& serdata, idl::SuperquadricReport& into) {
  const ReportSerdata& s = as_report(&serdata);
  decode_report(s.bytes(), s.size, into);
  idl::validate(into);
}

void write_report_wire(dds_entity_t writer, const ddsi_sertype* sertype, const sfc_report_SuperquadricReport& wire,
                       const std::string& subject) {
  thread_local Report value;   // reused: write_wire forwards samples one after another
  idl::copy_from_wire(wire, value);
  ReportSerdata* d = allocate(sertype, SDK_DATA, encoded_report_size(value));
  if (d == nullptr) throw DdsError(DDS_RETCODE_OUT_OF_RESOURCES, "write_wire(" + subject + "): out of memory");
  encode_report(value, wire.part_count, d->bytes());
  // dds_writecdr takes over our reference, also when it fails.
  check(dds_writecdr(writer, finish(d, sertype->serdata_basehash)), "dds_writecdr", subject);
}

}  // namespace sfc::dds::detail
