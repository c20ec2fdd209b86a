// Checks that a report value satisfies the report format (docs/report-format.md) before it is
// written or after it is received. Each check throws MalformedSample with a message in the style
// "SuperquadricReport 'ranger3d-01' #42: parts[1].residual.mean_m = nan. Violated constraint:
// finite and >= 0", so a subscriber can log exactly what a bad publisher sent.
//
//   sfc::idl::validate(report);   // throws sfc::idl::MalformedSample
#pragma once

#include "sfc/idl/c_conversion.hpp"
#include "sfc/idl/types.hpp"

namespace sfc::idl {

void validate(const SuperquadricReport& report);
void validate(const Alarm& alarm);
void validate(const BrickHealth& health);
void validate(const GeometryBlob& blob);

}  // namespace sfc::idl
