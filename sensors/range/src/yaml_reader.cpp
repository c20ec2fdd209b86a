#include "sfc/range/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sfc::range {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a sequence of " + std::to_string(node.size());
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

std::string constraint(const std::string& key, Bounds b) {
  const bool has_min = std::isfinite(b.min), has_max = std::isfinite(b.max);
  if (has_min && has_max) return format_number(b.min) + " <= " + key + " <= " + format_number(b.max);
  if (has_min) return key + " >= " + format_number(b.min);
  if (has_max) return key + " <= " + format_number(b.max);
  return key + " is a finite number";
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::string nearest_name(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

YamlReader::YamlReader(std::filesystem::path file) : file_(std::move(file)) {
  std::ifstream in(file_, std::ios::binary);
  if (!in) throw InputError(file_, 0, 0, "cannot open the file for reading");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    root_ = YAML::Load(buffer.str());
  } catch (const YAML::ParserException& e) {
    throw InputError(file_, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
}

YamlReader::YamlReader(std::filesystem::path file, const std::string& text) : file_(std::move(file)) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file_, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& what) const {
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (mark.is_null()) throw InputError(file_, 0, 0, what);
  throw InputError(file_, mark.line + 1, mark.column + 1, what);
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) fail(node.IsDefined() ? node : root_, what + " must be a map, found " + describe(node));
}

void YamlReader::expect_sequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence())
    fail(node.IsDefined() ? node : root_, what + " must be a sequence, found " + describe(node));
}

void YamlReader::expect_keys(const YAML::Node& map, const std::vector<std::string>& valid) const {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    std::string message = "unknown key '" + key + "'.";
    const std::string near = nearest_name(key, valid);
    if (!near.empty()) message += " Did you mean '" + near + "'?";
    message += " Valid keys here: " + join(valid);
    fail(it->first, message);
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key) const {
  YAML::Node value = map[key];
  if (!value.IsDefined()) fail(map, "missing required key '" + key + "'");
  return value;
}

double YamlReader::as_number(const YAML::Node& node, const std::string& key, Bounds bounds) const {
  if (!node.IsScalar()) fail(node, key + " must be a number, found " + describe(node));
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, key + " must be a number, found " + describe(node));
  }
  if (!std::isfinite(v) || v < bounds.min || v > bounds.max)
    fail(node, key + " = " + node.Scalar() + ". Violated constraint: " + constraint(key, bounds));
  return v;
}

double YamlReader::number(const YAML::Node& map, const std::string& key, std::optional<double> fallback,
                          Bounds bounds) const {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) {
    if (fallback) return *fallback;
    fail(map, "missing required key '" + key + "' (a number)");
  }
  return as_number(node, key, bounds);
}

long long YamlReader::integer(const YAML::Node& map, const std::string& key,
                              std::optional<long long> fallback, Bounds bounds) const {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) {
    if (fallback) return *fallback;
    fail(map, "missing required key '" + key + "' (an integer)");
  }
  const double v = as_number(node, key, bounds);
  if (v != std::floor(v)) fail(node, key + " = " + node.Scalar() + ". Violated constraint: " + key + " is an integer");
  return static_cast<long long>(v);
}

std::string YamlReader::text(const YAML::Node& map, const std::string& key,
                             std::optional<std::string> fallback) const {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) {
    if (fallback) return *fallback;
    fail(map, "missing required key '" + key + "' (a string)");
  }
  if (!node.IsScalar()) fail(node, key + " must be a string, found " + describe(node));
  return node.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& map, const std::string& key, std::size_t n,
                                        std::optional<std::vector<double>> fallback, Bounds bounds) const {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) {
    if (fallback) return *fallback;
    fail(map, "missing required key '" + key + "' (a sequence of " + std::to_string(n) + " numbers)");
  }
  if (!node.IsSequence() || node.size() != n)
    fail(node, key + " must be a sequence of " + std::to_string(n) + " numbers, found " + describe(node));
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(as_number(node[i], key + "[" + std::to_string(i) + "]", bounds));
  return out;
}

Eigen::Vector3d YamlReader::vector3(const YAML::Node& map, const std::string& key,
                                    std::optional<Eigen::Vector3d> fallback, Bounds bounds) const {
  std::optional<std::vector<double>> f;
  if (fallback) f = std::vector<double>{fallback->x(), fallback->y(), fallback->z()};
  const auto v = numbers(map, key, 3, f, bounds);
  return {v[0], v[1], v[2]};
}

std::vector<double> YamlReader::number_list(const YAML::Node& map, const std::string& key) const {
  const YAML::Node node = required(map, key);
  if (!node.IsSequence()) fail(node, key + " must be a sequence of numbers, found " + describe(node));
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(as_number(node[i], key + "[" + std::to_string(i) + "]", {}));
  return out;
}

}  // namespace sfc::range
