// Where a brick keeps its vehicles' references: one folder per vehicle id in a references
// directory, holding the reference's underside (surface.ply: points with normals, vehicle frame,
// binary PLY) and what it came from (reference.json: vehicle id, inspection id, time, passes,
// coverage, points). Both files are written beside their final names and renamed into place, the
// metadata last, so a reader sees the old reference or the new one, never half of one.
//
//   sfc::threat::ReferenceStore store("/var/lib/sfc/references");
//   if (auto ref = store.load("AB-123-CD")) check_underside(ref->surface, surface);
//   else store.save({.vehicle_id = "AB-123-CD", .surface = surface});
#pragma once

#include <sfc/geometry/point_cloud.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sfc::threat {

// A reference that cannot be read or written: names the file and what is wrong.
class ReferenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Reference {
  std::string vehicle_id;
  std::uint64_t inspection_id = 0;
  std::int64_t time_ns = 0;
  std::uint32_t passes = 0;
  double coverage = 0;
  geometry::PointCloud surface;  // with normals, vehicle frame
};

class ReferenceStore {
 public:
  explicit ReferenceStore(std::filesystem::path directory);

  // Vehicle ids are file names: letters, digits, '.', '_' and '-', 1 to 64 of them, not starting
  // with '.'. Empty when valid, otherwise why not.
  static std::string check_vehicle_id(const std::string& id);

  std::optional<Reference> load(const std::string& vehicle_id) const;  // nullopt: none stored
  void save(const Reference& reference) const;
  std::vector<std::string> vehicles() const;  // sorted
  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path folder(const std::string& vehicle_id) const;
  std::filesystem::path directory_;
};

}  // namespace sfc::threat
