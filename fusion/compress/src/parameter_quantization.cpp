#include "sfc/compress/parameter_quantization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sfc::compress {

const std::array<const char*, kParameterCount> kParameterNames = {
    "size_x",        "size_y",        "size_z",       "epsilon1",      "epsilon2",
    "rotation_phi",  "rotation_theta", "rotation_psi",   "translation_x", "translation_y",
    "translation_z", "taper_x",       "taper_y",      "bend_curvature", "bend_angle"};

namespace {

constexpr double kMaxCode = 65535.0;

float float_at_most(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

float float_at_least(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

QuantizedParameters quantize(std::span<const ParameterVector> parts) {
  QuantizedParameters out;
  out.codes.resize(parts.size());
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const double v = parts[p][i];
      if (!std::isfinite(v) || std::abs(v) > 1e30) {
        throw std::invalid_argument("quantize: parts[" + std::to_string(p) + "]." + kParameterNames[i] + " = " +
                                    std::to_string(v) + ". Violated constraint: finite and |value| <= 1e30");
      }
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (parts.empty()) continue;
    const float origin = float_at_most(lo);
    // Rounding the step up guarantees origin + 65535 * step >= hi, so no code is clamped.
    float step = float_at_least((hi - static_cast<double>(origin)) / kMaxCode);
    while (static_cast<double>(origin) + kMaxCode * static_cast<double>(step) < hi) {
      step = std::nextafter(step, std::numeric_limits<float>::infinity());
    }
    out.table.origin[i] = origin;
    out.table.step[i] = step;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      double code = 0.0;
      if (step > 0.0F) code = std::round((parts[p][i] - static_cast<double>(origin)) / static_cast<double>(step));
      out.codes[p][i] = static_cast<std::uint16_t>(std::clamp(code, 0.0, kMaxCode));
    }
  }
  return out;
}

ParameterVector dequantize(const QuantizationTable& table, const ParameterCodes& codes) {
  ParameterVector v{};
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    v[i] = static_cast<double>(table.origin[i]) + static_cast<double>(codes[i]) * static_cast<double>(table.step[i]);
  }
  return v;
}

}  // namespace sfc::compress
