// How sfc-listen shows what arrives: one human-readable block, or one JSON object per line
// (--json, for scripts: `sfc listen --json | jq`). Every line names the brick and sequence number.
//
//   std::cout << sfc::listen::format_report(report, parameters, latency_ms, /*json=*/false);
#pragma once

#include <string>
#include <vector>

#include "sfc/compress/parameter_quantization.hpp"
#include "sfc/idl/types.hpp"
#include "sfc/listen/sequence_tracker.hpp"

namespace sfc::listen {

std::string format_report(const idl::SuperquadricReport& report, const std::vector<compress::ParameterVector>& parameters,
                          double latency_ms, bool json);
std::string format_alarm(const idl::Alarm& alarm, double latency_ms, bool json);
std::string format_health(const idl::BrickHealth& health, bool json);
std::string format_blob(const idl::GeometryBlob& blob, bool json);
// Empty for first/next; a line for gap, duplicate and late arrivals.
std::string format_sequence_event(const std::string& stream, std::uint64_t sequence, const SequenceEvent& event, bool json);
std::string format_error(const std::string& what, const std::string& message, bool json);

}  // namespace sfc::listen
