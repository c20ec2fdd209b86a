// Reading YAML nodes as a strict manifest reader needs them: locations, scalar conversions that refuse
// rather than guess, descriptions of what was found, and maps checked for unknown and duplicate keys.
// Internal to sfc_manifest.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "sfc/manifest/diagnostic.hpp"

namespace sfc::manifest::detail {

// The node's place (yaml-cpp marks are 0-based), or `fallback` when the node has none.
Location location_of(const YAML::Node& node, const std::string& file, const Location& fallback = {});

// A quoted or !!str-tagged scalar is a string whatever it looks like.
bool is_quoted(const YAML::Node& node);

// What was found, for messages: 'text' for a scalar, "a list", "a map", "an empty value".
std::string describe(const YAML::Node& node);

// Plain scalars only; nullopt when the text is not such a literal. Integers are decimal, 0x hex or
// 0o octal with an optional sign; out-of-range integers are nullopt too. Numbers must be finite.
std::optional<std::int64_t> to_integer(const YAML::Node& node);
std::optional<double> to_number(const YAML::Node& node);
std::optional<bool> to_boolean(const YAML::Node& node);  // true/True/TRUE, false/False/FALSE

std::string quote(std::string_view text);  // 'text', shortened when long

// Where `text` first stops being UTF-8 (a stray continuation byte, a truncated or overlong sequence, a
// surrogate or a code point past U+10FFFF): the byte's offset, or nullopt when all of it is UTF-8.
std::optional<std::size_t> invalid_utf8_offset(std::string_view text);
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");
std::string show(const nlohmann::json& value);  // strings single-quoted, the rest as JSON
// Shortest text that reads back as the same double: 2 not 2.0, 0.1 not 0.10000000000000001.
std::string format_number(double value);
std::string format_number(const nlohmann::json& number);  // integers as they are, floats as above
// The 1-based "line L, column C" of a location, for pointing back at an earlier definition.
std::string line_column(const Location& where);

// In the order a reader meets them in the file: by line, then column (unknown places last).
void sort_by_place(std::vector<Diagnostic>& diagnostics);

struct MapEntry {
  std::string key;
  YAML::Node value;
  Location key_where;
  Location value_where;  // the key's location when the value is empty
};

// The entries of a YAML map in order, the first of each key. Reports (into `diagnostics`) keys that are
// not scalars, duplicate keys, and keys not in `valid_keys` with a did-you-mean; `context` completes
// "unknown key 'x' ..." (e.g. "in module 'stats'"). An empty `valid_keys` accepts any key.
std::vector<MapEntry> read_map(const YAML::Node& map, const std::string& file, std::string_view context,
                               const std::vector<std::string>& valid_keys, std::vector<Diagnostic>& diagnostics);

}  // namespace sfc::manifest::detail
