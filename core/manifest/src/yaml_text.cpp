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
    std::size_t cut = limit;  // not inside a UTF-8 sequence
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    out.append(text.substr(0, cut));
    out += "...";
  } else {
    out.append(text);
  }
  out += "'";
  return out;
}

std::optional<std::size_t> invalid_utf8_offset(std::string_view text) {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    // The lead byte fixes the length and the range of the second byte (RFC 3629, table 3-7 of Unicode),
    // which rules out overlong forms, surrogates and code points past U+10FFFF.
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) length = 2;
    else if (c == 0xE0) length = 3, low = 0xA0;
    else if (c == 0xED) length = 3, high = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) length = 3;
    else if (c == 0xF0) length = 4, low = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) length = 4;
    else if (c == 0xF4) length = 4, high = 0x8F;
    else return i;
    if (i + length > n) return i;
    if (p[i + 1] < low || p[i + 1] > high) return i;
    for (std::size_t k = 2; k < length; ++k)
      if ((p[i + k] & 0xC0) != 0x80) return i;
    i += length;
  }
  return std::nullopt;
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
