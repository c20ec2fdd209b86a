#include "yaml_text.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <regex>

#include "sfc/manifest/suggest.hpp"

namespace sfc::manifest::detail {

Location location_of(const YAML::Node& node, const std::string& file, const Location& fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0 || mark.column < 0) return fallback;
  return Location{file, mark.line + 1, mark.column + 1};
}

bool is_quoted(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  return tag == "!" || tag == "tag:yaml.org,2002:str";
}

std::string quote(std::string_view text) {
  constexpr std::size_t limit = 60;
  std::string out = "'";
  if (text.size() > limit) {
    out.append(text.substr(0, limit));
    out += "...";
  } else {
    out.append(text);
  }
  out += "'";
  return out;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return quote(node.Scalar());
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: break;
  }
  return "an empty value";
}

namespace {

bool plain_scalar(const YAML::Node& node) { return node.IsScalar() && !is_quoted(node); }

}  // namespace

std::optional<std::int64_t> to_integer(const YAML::Node& node) {
  if (!plain_scalar(node)) return std::nullopt;
  std::string_view text = node.Scalar();
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'o')) {
    base = text[1] == 'x' ? 16 : 8;
    text.remove_prefix(2);
  }
  if (text.empty()) return std::nullopt;
  std::uint64_t magnitude = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), magnitude, base);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  constexpr auto max = static_cast<std::uint64_t>(INT64_MAX);
  if (negative) {
    if (magnitude > max + 1) return std::nullopt;
    return magnitude == max + 1 ? INT64_MIN : -static_cast<std::int64_t>(magnitude);
  }
  if (magnitude > max) return std::nullopt;
  return static_cast<std::int64_t>(magnitude);
}

std::optional<double> to_number(const YAML::Node& node) {
  if (!plain_scalar(node)) return std::nullopt;
  // The YAML 1.2 core schema's number forms; from_chars alone would also take "inf" and "nan".
  static const std::regex number(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  const std::string& text = node.Scalar();
  if (!std::regex_match(text, number)) {
    if (auto integer = to_integer(node)) return static_cast<double>(*integer);
    return std::nullopt;
  }
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<bool> to_boolean(const YAML::Node& node) {
  if (!plain_scalar(node)) return std::nullopt;
  const std::string& text = node.Scalar();
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out.append(separator);
    out += items[i];
  }
  return out;
}

std::string show(const nlohmann::json& value) {
  if (value.is_string()) return quote(value.get_ref<const std::string&>());
  if (value.is_number_float()) return format_number(value.get<double>());
  return value.dump();
}

std::string format_number(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : nlohmann::json(value).dump();
}

std::string format_number(const nlohmann::json& number) {
  return number.is_number_float() ? format_number(number.get<double>()) : number.dump();
}

void sort_by_place(std::vector<Diagnostic>& diagnostics) {
  const auto key = [](const Diagnostic& d) {
    return std::pair(d.where.line > 0 ? d.where.line : INT_MAX, d.where.column);
  };
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return key(a) < key(b); });
}

std::string line_column(const Location& where) {
  return "line " + std::to_string(where.line) + ", column " + std::to_string(where.column);
}

std::vector<MapEntry> read_map(const YAML::Node& map, const std::string& file, std::string_view context,
                               const std::vector<std::string>& valid_keys, std::vector<Diagnostic>& diagnostics) {
  std::vector<MapEntry> entries;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    const Location key_where = location_of(key, file);
    if (!key.IsScalar()) {
      diagnostics.push_back({key_where, "a key " + std::string(context) + " must be a name, found " + describe(key)});
      continue;
    }
    MapEntry entry{key.Scalar(), it->second, key_where,
                   it->second.IsNull() ? key_where : location_of(it->second, file, key_where)};
    const auto first = std::find_if(entries.begin(), entries.end(), [&](const MapEntry& e) { return e.key == entry.key; });
    if (first != entries.end()) {
      diagnostics.push_back({key_where, "duplicate key " + quote(entry.key) + " " + std::string(context) +
                                            " (first at " + line_column(first->key_where) +
                                            "); YAML would silently keep only one of them"});
      continue;
    }
    if (!valid_keys.empty() && std::find(valid_keys.begin(), valid_keys.end(), entry.key) == valid_keys.end()) {
      std::string message = "unknown key " + quote(entry.key) + " " + std::string(context);
      const auto guess = nearest(entry.key, valid_keys);
      message += guess ? "; did you mean " + quote(*guess) + "?" : std::string(".");
      message += " Valid keys: " + join(valid_keys);
      diagnostics.push_back({key_where, std::move(message)});
      continue;
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace sfc::manifest::detail
