// Quantization of superquadric parameter sets to 16-bit codes with a known error bound.
//
// A report carries, per parameter i, an origin and a step (float32) shared by all parts, and per
// part 15 uint16 codes: value_i = origin[i] + code_i * step[i], evaluated in double precision.
// quantize() picks origin[i] <= the smallest value and step[i] >= range / 65535, both rounded
// outward to float, so every part's value is within step[i] / 2 of its reconstruction:
//
//   |v - dequantize(v)|_i <= step[i] / 2      (the bound is in the report: a reader knows it)
//
// Four parts cost 15 x 8 bytes of table + 4 x 30 bytes of codes = 240 bytes, the same as the
// seed paper's 60 floats, but with an exact bound instead of float's relative precision and a
// cost per extra part of 30 bytes instead of 60. Parameter order is sfc::superquadric's
// Parameters::to_array/from_array: a1 a2 a3, epsilon1, epsilon2, Z-Y-Z Euler angles phi theta psi,
// translation x y z, taper kx ky, bend curvature k, bend angle alpha.
//
//   std::vector<sfc::compress::ParameterVector> parts = ...;
//   sfc::compress::QuantizedParameters q = sfc::compress::quantize(parts);
//   sfc::compress::ParameterVector back = sfc::compress::dequantize(q.table, q.codes[0]);
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace sfc::compress {

inline constexpr std::size_t kParameterCount = 15;
using ParameterVector = std::array<double, kParameterCount>;
using ParameterCodes = std::array<std::uint16_t, kParameterCount>;

// Names used in error messages and docs, in array order.
extern const std::array<const char*, kParameterCount> kParameterNames;

struct QuantizationTable {
  std::array<float, kParameterCount> origin{};
  std::array<float, kParameterCount> step{};
  // The largest |v - dequantize(v)| for parameter i of any part this table was made for.
  double error_bound(std::size_t i) const { return 0.5 * static_cast<double>(step[i]); }
};

struct QuantizedParameters {
  QuantizationTable table;
  std::vector<ParameterCodes> codes;   // one per part, in input order
};

// Throws std::invalid_argument naming the part and parameter when a value is not finite.
QuantizedParameters quantize(std::span<const ParameterVector> parts);

ParameterVector dequantize(const QuantizationTable& table, const ParameterCodes& codes);

}  // namespace sfc::compress
