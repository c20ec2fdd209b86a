#include "sfc/anomaly/reference_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace sfc::anomaly {

namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& what) {
  throw std::runtime_error(origin + ": " + what);
}

}  // namespace

PartSet parse_reference(std::string_view text, const std::string& origin) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    fail(origin, std::string("not JSON (") + e.what() + "); valid: an anomaly reference, see docs/anomaly.md");
  }
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string() ||
      doc["format"].get_ref<const std::string&>() != kReferenceFormat)
    fail(origin, std::string("\"format\" is not \"") + kReferenceFormat + "\"; valid: a file the anomaly plugin recorded");
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int>() != kReferenceVersion)
    fail(origin, "\"version\" is " + (doc.contains("version") ? doc["version"].dump() : std::string("absent")) +
                     "; valid: " + std::to_string(kReferenceVersion));
  if (!doc.contains("parts") || !doc["parts"].is_array()) fail(origin, "\"parts\" is not an array; valid: a list of parts");
  PartSet parts;
  for (std::size_t i = 0; i < doc["parts"].size(); ++i) {
    const auto& j = doc["parts"][i];
    const std::string where = "parts[" + std::to_string(i) + "]";
    if (!j.is_object()) fail(origin, where + " is not an object");
    Part p;
    if (!j.contains("label") || !j["label"].is_number_integer()) fail(origin, where + ".label is not an integer");
    if (j["label"].get<std::int64_t>() < INT32_MIN || j["label"].get<std::int64_t>() > INT32_MAX ||
        (j["label"].is_number_unsigned() && j["label"].get<std::uint64_t>() > INT32_MAX))
      fail(origin, where + ".label = " + j["label"].dump() + "; valid: an integer in -2147483648..2147483647");
    p.label = j["label"].get<int>();
    if (j.contains("point_count")) {
      if (!j["point_count"].is_number_unsigned() || j["point_count"].get<std::uint64_t>() > UINT32_MAX)
        fail(origin, where + ".point_count is not a count; valid: an integer 0..4294967295");
      p.point_count = j["point_count"].get<uint32_t>();
    }
    const auto& params = j.contains("params") ? j["params"] : nlohmann::json();
    if (!params.is_array() || params.size() != 15)
      fail(origin, where + ".params has " + (params.is_array() ? std::to_string(params.size()) : std::string("no")) +
                       " numbers; valid: 15, a1 a2 a3 e1 e2 phi theta psi tx ty tz kx ky k alpha");
    for (std::size_t k = 0; k < 15; ++k) {
      if (!params[k].is_number() || !std::isfinite(params[k].get<double>()))
        fail(origin, where + ".params[" + std::to_string(k) + "] is not a finite number");
      p.params[k] = params[k].get<double>();
    }
    for (int k = 0; k < 3; ++k)
      if (!(p.params[k] > 0)) fail(origin, where + ".params[" + std::to_string(k) + "] (a size) is not > 0");
    for (int k = 3; k < 5; ++k)
      if (!(p.params[k] > 0 && p.params[k] < 2))
        fail(origin, where + ".params[" + std::to_string(k) + "] (a shape exponent) = " + std::to_string(p.params[k]) +
                         "; valid: 0 < epsilon < 2");
    if (j.contains("residual_mean") && !(j["residual_mean"].is_number() && j["residual_mean"].get<double>() >= 0))
      fail(origin, where + ".residual_mean = " + j["residual_mean"].dump() + "; valid: a number >= 0 (metres)");
    p.residual_mean = j.value("residual_mean", 0.0);
    parts.push_back(p);
  }
  return parts;
}

PartSet read_reference(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot be read; valid: a reference the anomaly plugin recorded (record_reference)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_reference(buffer.str(), path);
}

std::string format_reference(const PartSet& parts, const std::string& note) {
  nlohmann::json doc = {{"format", kReferenceFormat}, {"version", kReferenceVersion}, {"note", note}};
  nlohmann::json list = nlohmann::json::array();
  for (const Part& p : parts) {
    auto c = p.centre();
    auto e = p.half_extents();
    list.push_back({{"label", p.label},
                    {"point_count", p.point_count},
                    {"params", p.params},
                    {"residual_mean", p.residual_mean},
                    // For a person reading the file; ignored when read back.
                    {"centre", {c.x(), c.y(), c.z()}},
                    {"half_extents", {e.x(), e.y(), e.z()}}});
  }
  doc["parts"] = std::move(list);
  return doc.dump(2) + "\n";
}

void write_reference(const std::string& path, const PartSet& parts, const std::string& note) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) fail(path, "cannot be written (" + tmp + " could not be created)");
    out << format_reference(parts, note);
    out.flush();
    if (!out) fail(path, "write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path, "could not replace it with " + tmp);
}

}  // namespace sfc::anomaly
