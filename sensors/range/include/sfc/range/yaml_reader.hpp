// YamlReader: typed, validated access to a YAML document with errors that point into the file.
//
// Shared by the calibration file (sfc::range) and the scene file (sfc::sim) so both report bad
// input the same way as the brick manifest: "file:line:column: what was found. what is valid",
// and an unknown key names the nearest valid key. Nothing is ignored silently: `expect_keys`
// rejects keys the caller does not know.
//
//   sfc::range::YamlReader doc("scene.yaml");            // throws InputError on a syntax error
//   YAML::Node root = doc.root();
//   doc.expect_map(root, "document");
//   doc.expect_keys(root, {"scene", "parts"});
//   double speed = doc.number(root["speed"], root, "speed", 0.5, {0.0, 10.0});
#pragma once

#include "sfc/range/input_error.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sfc::range {

struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

// Levenshtein-nearest candidate, or empty if none is close enough to be a plausible typo.
std::string nearest_name(std::string_view word, const std::vector<std::string>& candidates);

class YamlReader {
 public:
  // Parses the file; a missing file or a YAML syntax error becomes an InputError.
  explicit YamlReader(std::filesystem::path file);
  // Parses text already in memory; `file` names it in messages.
  YamlReader(std::filesystem::path file, const std::string& text);

  const YAML::Node& root() const noexcept { return root_; }
  const std::filesystem::path& file() const noexcept { return file_; }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;

  void expect_map(const YAML::Node& node, const std::string& what) const;
  void expect_sequence(const YAML::Node& node, const std::string& what) const;
  // Every key of `map` must be one of `valid`; otherwise fails naming the nearest valid key.
  void expect_keys(const YAML::Node& map, const std::vector<std::string>& valid) const;
  // Fails unless `map` has `key`.
  YAML::Node required(const YAML::Node& map, const std::string& key) const;

  // Number at map[key] (or `fallback` if absent and a fallback is given) within `bounds`.
  double number(const YAML::Node& map, const std::string& key, std::optional<double> fallback,
                Bounds bounds = {}) const;
  long long integer(const YAML::Node& map, const std::string& key, std::optional<long long> fallback,
                    Bounds bounds = {}) const;
  std::string text(const YAML::Node& map, const std::string& key,
                   std::optional<std::string> fallback) const;
  // A sequence of exactly n numbers, each within bounds.
  std::vector<double> numbers(const YAML::Node& map, const std::string& key, std::size_t n,
                              std::optional<std::vector<double>> fallback, Bounds bounds = {}) const;
  Eigen::Vector3d vector3(const YAML::Node& map, const std::string& key,
                          std::optional<Eigen::Vector3d> fallback, Bounds bounds = {}) const;
  // A sequence of any length of numbers (used for polynomial coefficients).
  std::vector<double> number_list(const YAML::Node& map, const std::string& key) const;

 private:
  double as_number(const YAML::Node& node, const std::string& key, Bounds bounds) const;
  std::filesystem::path file_;
  YAML::Node root_;
};

}  // namespace sfc::range
