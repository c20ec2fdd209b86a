#include "sfc/threat/reference_store.hpp"

#include <sfc/geometry/geometry_io_error.hpp>
#include <sfc/geometry/point_io.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <system_error>

namespace sfc::threat {
namespace fs = std::filesystem;

ReferenceStore::ReferenceStore(fs::path directory) : directory_(std::move(directory)) {}

std::string ReferenceStore::check_vehicle_id(const std::string& id) {
  const bool ok_chars = std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
  });
  if (id.empty() || id.size() > 64 || !ok_chars || id.front() == '.')
    return "vehicle id '" + id + "': valid ids are 1 to 64 letters, digits, '.', '_' or '-', not starting with '.'";
  return {};
}

fs::path ReferenceStore::folder(const std::string& vehicle_id) const {
  if (auto why = check_vehicle_id(vehicle_id); !why.empty()) throw ReferenceError(why);
  return directory_ / vehicle_id;
}

std::optional<Reference> ReferenceStore::load(const std::string& vehicle_id) const {
  const fs::path dir = folder(vehicle_id);
  const fs::path meta = dir / "reference.json", surface = dir / "surface.ply";
  std::error_code ec;
  if (!fs::exists(meta, ec)) return std::nullopt;
  Reference r;
  try {
    std::ifstream in(meta);
    const auto j = nlohmann::json::parse(in);
    r.vehicle_id = j.at("vehicle_id").get<std::string>();
    r.inspection_id = j.at("inspection_id").get<std::uint64_t>();
    r.time_ns = j.at("time_ns").get<std::int64_t>();
    r.passes = j.at("passes").get<std::uint32_t>();
    r.coverage = j.at("coverage").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw ReferenceError(meta.string() + ": " + e.what() +
                         " (valid: an object with vehicle_id, inspection_id, time_ns, passes, coverage)");
  }
  if (r.vehicle_id != vehicle_id)
    throw ReferenceError(meta.string() + ": vehicle_id is '" + r.vehicle_id + "', expected '" + vehicle_id + "'");
  try {
    r.surface = geometry::read_points(surface);
  } catch (const geometry::GeometryIoError& e) {
    throw ReferenceError(std::string("reference of ") + vehicle_id + ": " + e.what());
  }
  if (!r.surface.has_normals() || r.surface.size() < 50)
    throw ReferenceError(surface.string() + ": " + std::to_string(r.surface.size()) +
                         " points" + (r.surface.has_normals() ? "" : " without normals") +
                         "; valid: at least 50 points with normals (nx ny nz)");
  return r;
}

void ReferenceStore::save(const Reference& r) const {
  const fs::path dir = folder(r.vehicle_id);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ReferenceError(dir.string() + ": cannot create the reference folder: " + ec.message());
  const fs::path meta = dir / "reference.json", surface = dir / "surface.ply";
  const fs::path meta_tmp = dir / ".reference.json.tmp", surface_tmp = dir / ".surface.ply.tmp";
  try {
    geometry::write_ply(surface_tmp, r.surface);
  } catch (const std::exception& e) {
    throw ReferenceError(surface_tmp.string() + ": " + e.what());
  }
  {
    nlohmann::json j{{"vehicle_id", r.vehicle_id}, {"inspection_id", r.inspection_id}, {"time_ns", r.time_ns},
                     {"passes", r.passes},         {"coverage", r.coverage},           {"points", r.surface.size()}};
    std::ofstream out(meta_tmp, std::ios::trunc);
    out << j.dump(2) << "\n";
    if (!out.flush()) throw ReferenceError(meta_tmp.string() + ": cannot be written");
  }
  fs::rename(surface_tmp, surface, ec);
  if (!ec) fs::rename(meta_tmp, meta, ec);
  if (ec) throw ReferenceError(dir.string() + ": cannot move the new reference into place: " + ec.message());
}

std::vector<std::string> ReferenceStore::vehicles() const {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory_, ec))
    if (entry.is_directory() && fs::exists(entry.path() / "reference.json"))
      ids.push_back(entry.path().filename().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace sfc::threat
