// Bridge between the C++ report values (types.hpp) and the C structs idlc generates from
// sfc_report.idl, which are what the Cyclone DDS C API writes and reads.
//
// Writing: WireSample<T> lays a value out as its wire struct without copying strings or byte
// payloads (it borrows them, so the value must outlive the use of get()); assign() lays out the
// next value reusing the same WireSample, so a writer that keeps one allocates nothing per sample.
// Reading: from_wire() copies a received struct into a value and rejects samples that break the
// report format (a part count that disagrees with the parts carried, an unknown enum value,
// non-finite numbers) with a MalformedSample naming the field, the value and the constraint. The
// overload into an existing value reuses its strings' and vectors' storage.
//
//   sfc::idl::WireSample<sfc::idl::SuperquadricReport> wire(report);
//   dds_write(writer, wire.get());
//   ...
//   sfc::idl::SuperquadricReport back = sfc::idl::from_wire(*received);   // may throw
//   sfc::idl::from_wire(*received, back);                                 // reuses back's buffers
//
// TopicTraits<T> names each type's DDS topic and its generated type descriptor, so generic code
// (sfc::dds::Topic<T>, Writer<T>, Reader<T>) needs nothing else.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sfc/idl/types.hpp"
#include "sfc_report.h"

namespace sfc::idl {

// A sample that does not satisfy the report format (docs/report-format.md).
class MalformedSample : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class T>
struct TopicTraits;

template <>
struct TopicTraits<SuperquadricReport> {
  using wire_type = sfc_report_SuperquadricReport;
  static constexpr const char* topic_name = "SfcSuperquadricReport";
  static const dds_topic_descriptor_t* descriptor() { return &sfc_report_SuperquadricReport_desc; }
};
template <>
struct TopicTraits<Alarm> {
  using wire_type = sfc_report_Alarm;
  static constexpr const char* topic_name = "SfcAlarm";
  static const dds_topic_descriptor_t* descriptor() { return &sfc_report_Alarm_desc; }
};
template <>
struct TopicTraits<BrickHealth> {
  using wire_type = sfc_report_BrickHealth;
  static constexpr const char* topic_name = "SfcBrickHealth";
  static const dds_topic_descriptor_t* descriptor() { return &sfc_report_BrickHealth_desc; }
};
template <>
struct TopicTraits<GeometryBlob> {
  using wire_type = sfc_report_GeometryBlob;
  static constexpr const char* topic_name = "SfcGeometryBlob";
  static const dds_topic_descriptor_t* descriptor() { return &sfc_report_GeometryBlob_desc; }
};

template <class T>
class WireSample;

template <>
class WireSample<SuperquadricReport> {
 public:
  WireSample() = default;
  explicit WireSample(const SuperquadricReport& value) { assign(value); }
  WireSample(const WireSample&) = delete;
  WireSample& operator=(const WireSample&) = delete;
  const sfc_report_SuperquadricReport* assign(const SuperquadricReport& value);
  const sfc_report_SuperquadricReport* get() const { return &wire_; }

 private:
  std::vector<sfc_report_SuperquadricPart> parts_;
  sfc_report_SuperquadricReport wire_{};
};

template <>
class WireSample<Alarm> {
 public:
  WireSample() = default;
  explicit WireSample(const Alarm& value) { assign(value); }
  WireSample(const WireSample&) = delete;
  WireSample& operator=(const WireSample&) = delete;
  const sfc_report_Alarm* assign(const Alarm& value);
  const sfc_report_Alarm* get() const { return &wire_; }

 private:
  sfc_report_Alarm wire_{};
};

template <>
class WireSample<BrickHealth> {
 public:
  WireSample() = default;
  explicit WireSample(const BrickHealth& value) { assign(value); }
  WireSample(const WireSample&) = delete;
  WireSample& operator=(const WireSample&) = delete;
  const sfc_report_BrickHealth* assign(const BrickHealth& value);
  const sfc_report_BrickHealth* get() const { return &wire_; }

 private:
  std::vector<sfc_report_ModuleHealth> modules_;
  sfc_report_BrickHealth wire_{};
};

template <>
class WireSample<GeometryBlob> {
 public:
  WireSample() = default;
  explicit WireSample(const GeometryBlob& value) { assign(value); }
  WireSample(const WireSample&) = delete;
  WireSample& operator=(const WireSample&) = delete;
  const sfc_report_GeometryBlob* assign(const GeometryBlob& value);
  const sfc_report_GeometryBlob* get() const { return &wire_; }

 private:
  sfc_report_GeometryBlob wire_{};
};

// Copy a received wire struct into a value; throws MalformedSample (see validation.hpp).
SuperquadricReport from_wire(const sfc_report_SuperquadricReport& wire);
Alarm from_wire(const sfc_report_Alarm& wire);
BrickHealth from_wire(const sfc_report_BrickHealth& wire);
GeometryBlob from_wire(const sfc_report_GeometryBlob& wire);
// The same into an existing value, reusing its storage; after a MalformedSample `into` holds a
// partial copy and must not be used as a value.
void from_wire(const sfc_report_SuperquadricReport& wire, SuperquadricReport& into);
void from_wire(const sfc_report_Alarm& wire, Alarm& into);
void from_wire(const sfc_report_BrickHealth& wire, BrickHealth& into);
void from_wire(const sfc_report_GeometryBlob& wire, GeometryBlob& into);
// The copy alone, without any check: for forwarding a struct as it is (Writer::write_wire).
void copy_from_wire(const sfc_report_SuperquadricReport& wire, SuperquadricReport& into);

}  // namespace sfc::idl
