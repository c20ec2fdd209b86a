// How sfc-fit prints a fit: JSON (the 15 parameters by name, residual statistics, inlier
// fraction, iterations, milliseconds) or a short human-readable summary.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sfc/superquadric/fit.hpp"

namespace sfc::fit_tool {

nlohmann::json to_json(const superquadric::FitResult& fit, std::optional<int> label = std::nullopt);
std::string to_text(const superquadric::FitResult& fit, std::optional<int> label = std::nullopt);

}  // namespace sfc::fit_tool
