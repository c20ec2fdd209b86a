// Fuzz harness: alarm, health, geometry and (idlc-typed) report samples as they arrive from the wire
// on Cyclone's own serializer, the receive path of sfc::dds::Reader for every topic but the report's
// own sertype (fuzz_dds_report): the serialized bytes become a serdata (Cyclone checks them), the
// serdata is read into the type's C struct, reused from sample to sample as the Reader reuses it, and
// from_wire() copies it into the value and checks the report format. The first input byte picks the
// type. A refused sample (no serdata, a failed read) or a MalformedSample is the documented outcome;
// nothing else may escape.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "sfc/idl/c_conversion.hpp"
#include "sfc/idl/validation.hpp"

namespace {

// A domain of this process alone: loopback, no multicast, no peers, nothing sent anywhere.
constexpr const char* kConfig =
    "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>none</ParticipantIndex><Peers></Peers></Discovery>"
    "<Tracing><Verbosity>none</Verbosity></Tracing>";

// The sertype Cyclone made for T's topic, found through a sample written and taken locally.
template <class T>
const ddsi_sertype* sertype_of(dds_entity_t participant) {
  using Traits = sfc::idl::TopicTraits<T>;
  const dds_entity_t topic = dds_create_topic(participant, Traits::descriptor(), Traits::topic_name, nullptr, nullptr);
  const dds_entity_t reader = dds_create_reader(participant, topic, nullptr, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, topic, nullptr, nullptr);
  if (topic < 0 || reader < 0 || writer < 0) std::abort();
  T value{};
  sfc::idl::WireSample<T> wire(value);
  if (dds_write(writer, wire.get()) != DDS_RETCODE_OK) std::abort();
  ddsi_serdata* serdata = nullptr;
  dds_sample_info_t info;
  if (dds_takecdr(reader, &serdata, 1, &info, 0) != 1) std::abort();  // local delivery is synchronous
  const ddsi_sertype* sertype = serdata->type;
  ddsi_serdata_unref(serdata);
  return sertype;  // the topic keeps it alive for the process's life
}

struct Domain {
  dds_entity_t participant;
  const ddsi_sertype* report;
  const ddsi_sertype* alarm;
  const ddsi_sertype* health;
  const ddsi_sertype* blob;
};

const Domain& domain() {
  static const Domain d = [] {
    const dds_domainid_t id = 200;
    if (dds_create_domain(id, kConfig) < 0) std::abort();
    const dds_entity_t participant = dds_create_participant(id, nullptr, nullptr);
    if (participant < 0) std::abort();
    return Domain{participant, sertype_of<sfc::idl::SuperquadricReport>(participant),
                  sertype_of<sfc::idl::Alarm>(participant), sertype_of<sfc::idl::BrickHealth>(participant),
                  sertype_of<sfc::idl::GeometryBlob>(participant)};
  }();
  return d;
}

template <class T>
void receive(const ddsi_sertype* sertype, const std::uint8_t* data, std::size_t size) {
  using Traits = sfc::idl::TopicTraits<T>;
  using Wire = typename Traits::wire_type;
  static Wire* const wire = [] {
    auto* w = static_cast<Wire*>(dds_alloc(sizeof(Wire)));
    std::memset(static_cast<void*>(w), 0, sizeof(Wire));
    return w;
  }();
  static T value;
  for (ddsi_serdata_kind kind : {SDK_DATA, SDK_KEY}) {
    const ddsrt_iovec_t iov{const_cast<std::uint8_t*>(data), static_cast<ddsrt_iov_len_t>(size)};
    ddsi_serdata* serdata = ddsi_serdata_from_ser_iov(sertype, kind, 1, &iov, size);
    if (serdata == nullptr) continue;  // Cyclone refused the bytes
    if (kind == SDK_DATA && ddsi_serdata_to_sample(serdata, wire, nullptr, nullptr)) {
      try {
        sfc::idl::from_wire(*wire, value);
        sfc::idl::validate(value);
      } catch (const sfc::idl::MalformedSample&) {
      }
    }
    ddsi_serdata_unref(serdata);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > (1u << 20)) return 0;
  const Domain& d = domain();
  switch (data[0] % 4) {
    case 0: receive<sfc::idl::Alarm>(d.alarm, data + 1, size - 1); break;
    case 1: receive<sfc::idl::BrickHealth>(d.health, data + 1, size - 1); break;
    case 2: receive<sfc::idl::GeometryBlob>(d.blob, data + 1, size - 1); break;
    case 3: receive<sfc::idl::SuperquadricReport>(d.report, data + 1, size - 1); break;
  }
  return 0;
}
