#include "config_validator.hpp"

#include <regex>

#include "sfc/manifest/suggest.hpp"
#include "yaml_text.hpp"

namespace sfc::manifest::detail {

namespace {

using nlohmann::json;

std::vector<std::string> types_of(const json& schema) {
  const auto it = schema.find("type");
  if (it == schema.end()) return {};
  if (it->is_string()) return {it->get<std::string>()};
  std::vector<std::string> types;
  for (const auto& t : *it) types.push_back(t.get<std::string>());
  return types;
}

bool object_like(const json& schema, const std::vector<std::string>& types) {
  if (types.empty()) return schema.contains("properties") || schema.contains("required") ||
                            schema.contains("additionalProperties");
  return std::find(types.begin(), types.end(), "object") != types.end();
}

std::string article(const std::string& type) {
  if (type == "object") return "a map";
  if (type == "array") return "a list";
  if (type == "integer") return "an integer";
  if (type == "number") return "a number";
  if (type == "boolean") return "a boolean (true or false)";
  if (type == "null") return "empty";
  return "a " + type;
}

std::string expected(const std::vector<std::string>& types) {
  std::string out;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i) out += i + 1 == types.size() ? " or " : ", ";
    out += article(types[i]);
  }
  return out;
}

// A plain scalar read the way YAML's core schema would when the schema does not say.
json infer_scalar(const YAML::Node& node) {
  if (!is_quoted(node)) {
    if (auto b = to_boolean(node)) return *b;
    if (auto i = to_integer(node)) return *i;
    if (auto d = to_number(node)) return *d;
  }
  return node.Scalar();
}

json infer(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return infer_scalar(node);
    case YAML::NodeType::Sequence: {
      json out = json::array();
      for (const auto& item : node) out.push_back(infer(item));
      return out;
    }
    case YAML::NodeType::Map: {
      json out = json::object();
      for (auto it = node.begin(); it != node.end(); ++it) out[it->first.Scalar()] = infer(it->second);
      return out;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: break;
  }
  return nullptr;
}

std::string format_bound(const json& bound) { return format_number(bound); }

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::size_t utf8_length(const std::string& text) {
  std::size_t n = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

// "lo <= name <= hi" with the bounds that exist; strict ones as '<'.
std::string interval(const std::string& name, const json* low, bool low_strict, const json* high, bool high_strict) {
  if (low && high)
    return format_bound(*low) + (low_strict ? " < " : " <= ") + name + (high_strict ? " < " : " <= ") +
           format_bound(*high);
  if (low) return name + (low_strict ? " > " : " >= ") + format_bound(*low);
  return name + (high_strict ? " < " : " <= ") + format_bound(*high);
}

const json* find_key(const json& schema, const char* key) {
  const auto it = schema.find(key);
  return it == schema.end() ? nullptr : &*it;
}

}  // namespace

json ConfigValidator::validate(const YAML::Node& node, const json& schema, const std::string& path, const Location& at) {
  bool ok = true;
  json value = convert(node, schema, path, at, ok);
  if (!ok) return value;
  const Location where = node.IsNull() ? at : location_of(node, file_, at);
  if (value.is_number()) check_number(node, value, schema, path, where);
  if (value.is_string()) check_string(value, schema, path, where);
  check_enum(value, schema, path, where);
  return value;
}

json ConfigValidator::convert(const YAML::Node& node, const json& schema, const std::string& path, const Location& at,
                              bool& ok) {
  const std::vector<std::string> types = types_of(schema);
  const Location where = node.IsNull() ? at : location_of(node, file_, at);
  if (types.empty()) {
    if (node.IsMap() || (node.IsNull() && object_like(schema, types))) return validate_object(node, schema, path, at);
    if (node.IsSequence()) return validate_array(node, schema, path, at);
    return infer(node);
  }
  for (const std::string& type : types) {
    if (type == "object" && node.IsMap()) return validate_object(node, schema, path, at);
    if (type == "array" && node.IsSequence()) return validate_array(node, schema, path, at);
    if (type == "null" && node.IsNull()) return nullptr;
    if (!node.IsScalar()) continue;
    if (type == "string" && (!json_strict_ || is_quoted(node))) return node.Scalar();
    if (type == "integer")
      if (auto i = to_integer(node)) return *i;
    if (type == "number")
      if (auto d = to_number(node)) return *d;
    if (type == "boolean")
      if (auto b = to_boolean(node)) return *b;
  }
  ok = false;
  std::string found = describe(node);
  if (node.IsScalar() && is_quoted(node)) {
    const YAML::Node plain(node.Scalar());
    if (to_number(plain) || to_boolean(plain)) found += " (quoted, so it is text; remove the quotes)";
  } else if (node.IsScalar() && std::find(types.begin(), types.end(), "boolean") != types.end()) {
    const std::string& text = node.Scalar();
    if (text == "yes" || text == "no" || text == "on" || text == "off")
      found += " (write true or false)";
  }
  error(where, subject_(path) + " must be " + expected(types) + ", found " + found);
  return nullptr;
}

json ConfigValidator::validate_object(const YAML::Node& node, const json& schema, const std::string& path,
                                      const Location& at) {
  const Location where = node.IsNull() ? at : location_of(node, file_, at);
  const json* properties = find_key(schema, "properties");
  const json* additional = find_key(schema, "additionalProperties");
  const bool closed = additional && additional->is_boolean() && !additional->get<bool>();
  const std::string context = "in " + subject_(path);

  std::vector<std::string> property_names;
  if (properties)
    for (const auto& [name, sub] : properties->items()) property_names.push_back(name);

  json out = json::object();
  const std::vector<MapEntry> entries =
      node.IsMap() ? read_map(node, file_, context, {}, diagnostics_) : std::vector<MapEntry>{};
  const std::string prefix = path.empty() ? "" : path + ".";
  for (const MapEntry& entry : entries) {
    const std::string child = prefix + entry.key;
    if (properties && properties->contains(entry.key)) {
      out[entry.key] = validate(entry.value, (*properties)[entry.key], child, entry.value_where);
    } else if (closed) {
      std::string message = "unknown key " + quote(entry.key) + " " + context;
      if (property_names.empty()) {
        message += ", which takes no keys";
      } else {
        const auto guess = nearest(entry.key, property_names);
        message += guess ? "; did you mean " + quote(*guess) + "?" : std::string(".");
        message += " Valid keys: " + join(property_names);
      }
      error(entry.key_where, std::move(message));
    } else if (additional && additional->is_object()) {
      out[entry.key] = validate(entry.value, *additional, child, entry.value_where);
    } else {
      out[entry.key] = validate(entry.value, json::object(), child, entry.value_where);
    }
  }

  if (const json* required = find_key(schema, "required")) {
    for (const auto& r : *required) {
      const std::string& name = r.get_ref<const std::string&>();
      if (out.contains(name) ||
          std::any_of(entries.begin(), entries.end(), [&](const MapEntry& e) { return e.key == name; }))
        continue;
      std::string message = subject_(path) + " is missing required key " + quote(name);
      if (properties && properties->contains(name)) {
        const json& sub = (*properties)[name];
        if (auto d = sub.find("description"); d != sub.end() && d->is_string())
          message += " (" + d->get<std::string>() + ")";
      }
      error(where, std::move(message));
    }
  }

  if (properties) {
    for (const auto& [name, sub] : properties->items()) {
      if (out.contains(name)) continue;
      if (std::any_of(entries.begin(), entries.end(), [&name = name](const MapEntry& e) { return e.key == name; })) continue;
      json fill = default_for(sub);
      if (!fill.is_null() || (sub.contains("default") && sub["default"].is_null())) out[name] = std::move(fill);
    }
  }
  return out;
}

json ConfigValidator::validate_array(const YAML::Node& node, const json& schema, const std::string& path,
                                     const Location& at) {
  const Location where = location_of(node, file_, at);
  const json* items = find_key(schema, "items");
  json out = json::array();
  std::size_t index = 0;
  for (const YAML::Node& item : node) {
    const std::string child = name_of(path) + "[" + std::to_string(index++) + "]";
    out.push_back(validate(item, items ? *items : json::object(), child, location_of(item, file_, where)));
  }
  const json* low = find_key(schema, "minItems");
  const json* high = find_key(schema, "maxItems");
  const std::size_t n = node.size();
  if ((low && n < low->get<std::size_t>()) || (high && n > high->get<std::size_t>())) {
    error(where, subject_(path) + " has " + plural(n, "item") + ". Violated constraint: " +
                     interval("size(" + name_of(path) + ")", low, false, high, false));
  }
  return out;
}

void ConfigValidator::check_number(const YAML::Node& node, const json& value, const json& schema,
                                   const std::string& path, const Location& at) {
  const double x = value.get<double>();
  const json* minimum = find_key(schema, "minimum");
  const json* maximum = find_key(schema, "maximum");
  const json* ex_minimum = find_key(schema, "exclusiveMinimum");
  const json* ex_maximum = find_key(schema, "exclusiveMaximum");
  const bool low_fails = (minimum && x < minimum->get<double>()) || (ex_minimum && x <= ex_minimum->get<double>());
  const bool high_fails = (maximum && x > maximum->get<double>()) || (ex_maximum && x >= ex_maximum->get<double>());
  if (!low_fails && !high_fails) return;
  // Show the whole range the value must lie in; where both an inclusive and a strict bound exist,
  // the one that failed.
  const bool low_strict = ex_minimum && (!minimum || x <= ex_minimum->get<double>());
  const bool high_strict = ex_maximum && (!maximum || x >= ex_maximum->get<double>());
  const json* low = low_strict ? ex_minimum : minimum;
  const json* high = high_strict ? ex_maximum : maximum;
  const std::string shown = node.IsScalar() ? node.Scalar() : value.dump();
  error(at, subject_(path) + " = " + shown + ". Violated constraint: " +
                interval(name_of(path), low, low_strict, high, high_strict));
}

void ConfigValidator::check_string(const json& value, const json& schema, const std::string& path, const Location& at) {
  const std::string& text = value.get_ref<const std::string&>();
  const json* low = find_key(schema, "minLength");
  const json* high = find_key(schema, "maxLength");
  const std::size_t n = utf8_length(text);
  if ((low && n < low->get<std::size_t>()) || (high && n > high->get<std::size_t>())) {
    error(at, subject_(path) + " = " + quote(text) + " is " + plural(n, "character") +
                  " long. Violated constraint: " + interval("length(" + name_of(path) + ")", low, false, high, false));
  }
  if (const json* pattern = find_key(schema, "pattern")) {
    const std::string& p = pattern->get_ref<const std::string&>();
    if (!std::regex_search(text, std::regex(p, std::regex::ECMAScript)))
      error(at, subject_(path) + " = " + quote(text) + " does not match the pattern " + quote(p));
  }
}

void ConfigValidator::check_enum(const json& value, const json& schema, const std::string& path, const Location& at) {
  const json* values = find_key(schema, "enum");
  if (!values) return;
  for (const auto& v : *values)
    if (v == value) return;
  std::vector<std::string> shown;
  std::vector<std::string> words;
  for (const auto& v : *values) {
    shown.push_back(v.is_string() ? v.get<std::string>() : v.dump());
    if (v.is_string()) words.push_back(v.get<std::string>());
  }
  std::string message = subject_(path) + " = " + show(value);
  const auto guess = value.is_string() ? nearest(value.get_ref<const std::string&>(), words) : std::nullopt;
  message += guess ? "; did you mean " + quote(*guess) + "?" : std::string(" is not one of the allowed values.");
  error(at, message + " Valid values: " + join(shown));
}

json default_for(const json& schema) {
  if (!schema.is_object()) return nullptr;
  const json* properties = find_key(schema, "properties");
  if (const json* d = find_key(schema, "default")) {
    json out = *d;
    if (out.is_object() && properties)
      for (const auto& [name, sub] : properties->items())
        if (!out.contains(name))
          if (json fill = default_for(sub); !fill.is_null()) out[name] = std::move(fill);
    return out;
  }
  // An optional object whose members have defaults: materialise it so the plugin sees them; an object
  // with required keys cannot be made up.
  const json* required = find_key(schema, "required");
  if (!properties || (required && !required->empty())) return nullptr;
  const std::vector<std::string> types = types_of(schema);
  if (!types.empty() && types != std::vector<std::string>{"object"}) return nullptr;
  json out = json::object();
  for (const auto& [name, sub] : properties->items())
    if (json fill = default_for(sub); !fill.is_null()) out[name] = std::move(fill);
  return out.empty() ? json(nullptr) : out;
}

YAML::Node to_yaml(const json& value) {
  switch (value.type()) {
    case json::value_t::object: {
      YAML::Node out(YAML::NodeType::Map);
      for (const auto& [key, item] : value.items()) out[key] = to_yaml(item);
      return out;
    }
    case json::value_t::array: {
      YAML::Node out(YAML::NodeType::Sequence);
      for (const auto& item : value) out.push_back(to_yaml(item));
      return out;
    }
    case json::value_t::string: {
      YAML::Node out(value.get<std::string>());
      out.SetTag("!");
      return out;
    }
    case json::value_t::boolean: return YAML::Node(value.get<bool>() ? "true" : "false");
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return YAML::Node(value.dump());
    default: break;
  }
  return YAML::Node(YAML::NodeType::Null);
}

}  // namespace sfc::manifest::detail
