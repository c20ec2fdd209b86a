// The report topic's own Cyclone sertype: Cyclone hands dds_write() the sfc::idl::SuperquadricReport
// value itself and our serdata serializes it straight to the XCDR bytes the idlc type produces
// (report_codec.hpp); on receive the serdata keeps the bytes and their key's location, and the
// Reader decodes them straight into its C++ values. Private to sfc_dds (and its tests); the
// public entry points are the detail:: functions in sfc/dds/endpoint.hpp.
#pragma once

#include <cstddef>
#include <cstdint>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include "report_codec.hpp"

namespace sfc::dds::detail {

// A serialized report sample: header, body and padding follow the struct in the same allocation.
struct ReportSerdata {
  ddsi_serdata c;            // first: Cyclone casts between the two
  std::uint32_t size;        // serialized size, the 4-byte encapsulation header included
  KeyLocation key;           // brick_id within the bytes (valid == false: unreadable, reported on take)
  const unsigned char* bytes() const { return reinterpret_cast<const unsigned char*>(this + 1); }
  unsigned char* bytes() { return reinterpret_cast<unsigned char*>(this + 1); }
};

const ddsi_serdata_ops& report_serdata_ops();
const ddsi_sertype_ops& report_sertype_ops();

// A new sertype holding the caller's one reference, to be handed to dds_create_topic_sertype,
// which takes it over.
ddsi_sertype* new_report_sertype();
// Frees a sertype that was never given to Cyclone (the tests use one unregistered).
void delete_report_sertype(ddsi_sertype* sertype);

// A serdata of `sertype` holding a copy of `size` serialized bytes (what from_ser builds from a
// received message); nullptr when out of memory. Refcount 1.
ddsi_serdata* report_serdata_from_bytes(const ddsi_sertype* sertype, ddsi_serdata_kind kind, const unsigned char* bytes,
                                        std::size_t size);

}  // namespace sfc::dds::detail
