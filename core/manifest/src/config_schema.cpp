#include "sfc/manifest/config_schema.hpp"

#include <regex>
#include <set>

#include "config_validator.hpp"
#include "sfc/manifest/suggest.hpp"
#include "yaml_text.hpp"

namespace sfc::manifest {

namespace {

using nlohmann::json;

const std::vector<std::string> supported_keywords = {
    "type",    "properties", "required",  "additionalProperties", "default",          "enum",
    "minimum", "maximum",    "exclusiveMinimum", "exclusiveMaximum", "minLength",     "maxLength",
    "pattern", "items",      "minItems",  "maxItems",             "description"};
// Annotations carry no constraint, so accepting them hides nothing. "format" is one too (as in
// JSON Schema 2019-09); the host reads "format": "path" to resolve a relative path against the
// manifest's directory.
const std::set<std::string> annotations = {"title", "$schema", "$id", "$comment", "examples",
                                           "readOnly", "writeOnly", "deprecated", "format"};
const std::set<std::string> unsupported_keywords = {
    "allOf", "anyOf", "oneOf", "not", "if", "then", "else", "const", "multipleOf",
    "patternProperties", "propertyNames", "dependencies", "dependentRequired", "dependentSchemas", "$ref",
    "$defs", "definitions", "contains", "minContains", "maxContains", "uniqueItems", "minProperties",
    "maxProperties", "prefixItems", "additionalItems", "unevaluatedProperties", "unevaluatedItems",
    "contentMediaType", "contentEncoding", "contentSchema", "$anchor", "$dynamicRef", "$dynamicAnchor",
    "$recursiveRef", "$recursiveAnchor", "$vocabulary"};
const std::vector<std::string> type_names = {"object", "array", "string", "number", "integer", "boolean", "null"};

// Which type each constraint keyword is about; "number" stands for integer too.
const std::vector<std::pair<std::string, std::string>> keyword_types = {
    {"properties", "object"},     {"required", "object"},         {"additionalProperties", "object"},
    {"minimum", "number"},        {"maximum", "number"},          {"exclusiveMinimum", "number"},
    {"exclusiveMaximum", "number"}, {"minLength", "string"},      {"maxLength", "string"},
    {"pattern", "string"},        {"items", "array"},             {"minItems", "array"},
    {"maxItems", "array"}};

std::string pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

class SchemaChecker {
 public:
  std::vector<std::string> run(const json& schema) {
    check(schema, "");
    return std::move(problems_);
  }

 private:
  void problem(const std::string& pointer, const std::string& message) {
    problems_.push_back((pointer.empty() ? "/" : pointer) + ": " + message);
  }

  void check(const json& schema, const std::string& pointer) {
    if (!schema.is_object()) {
      problem(pointer, "a schema must be a JSON object, found " + schema.dump());
      return;
    }
    const std::size_t before = problems_.size();
    for (const auto& [key, value] : schema.items()) {
      if (std::find(supported_keywords.begin(), supported_keywords.end(), key) != supported_keywords.end()) continue;
      if (annotations.count(key)) continue;
      if (unsupported_keywords.count(key)) {
        problem(pointer, "keyword '" + key + "' is not supported by the host's schema subset (supported: " +
                             detail::join(supported_keywords) + ")");
      } else {
        const auto guess = nearest(key, supported_keywords);
        problem(pointer, "unknown keyword '" + key + "'" + (guess ? "; did you mean '" + *guess + "'?" : std::string()));
      }
    }
    const std::vector<std::string> types = check_type(schema, pointer);
    check_applicability(schema, pointer, types);

    if (auto it = schema.find("properties"); it != schema.end()) {
      if (!it->is_object()) {
        problem(pointer, "'properties' must be an object mapping names to schemas, found " + it->dump());
      } else {
        for (const auto& [name, sub] : it->items()) check(sub, pointer + "/properties/" + pointer_escape(name));
      }
    }
    if (auto it = schema.find("required"); it != schema.end()) check_required(schema, *it, pointer);
    if (auto it = schema.find("additionalProperties"); it != schema.end()) {
      if (it->is_object()) check(*it, pointer + "/additionalProperties");
      else if (!it->is_boolean())
        problem(pointer, "'additionalProperties' must be a boolean or a schema, found " + it->dump());
    }
    if (auto it = schema.find("items"); it != schema.end()) {
      if (it->is_array()) problem(pointer, "'items' as a list of schemas (tuple form) is not supported; give one schema");
      else check(*it, pointer + "/items");
    }
    if (auto it = schema.find("enum"); it != schema.end()) {
      if (!it->is_array() || it->empty()) problem(pointer, "'enum' must be a non-empty array of values, found " + it->dump());
    }
    for (const char* key : {"minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"}) {
      if (auto it = schema.find(key); it != schema.end() && !it->is_number()) {
        problem(pointer, "'" + std::string(key) + "' must be a number, found " + it->dump() +
                             (it->is_boolean() ? " (the draft-04 boolean form is not supported; give the bound)" : ""));
      }
    }
    check_order(schema, pointer, "minimum", "maximum");
    for (const char* key : {"minLength", "maxLength", "minItems", "maxItems"}) {
      if (auto it = schema.find(key); it != schema.end() && !(it->is_number_integer() && it->get<std::int64_t>() >= 0))
        problem(pointer, "'" + std::string(key) + "' must be a non-negative integer, found " + it->dump());
    }
    check_order(schema, pointer, "minLength", "maxLength");
    check_order(schema, pointer, "minItems", "maxItems");
    if (auto it = schema.find("pattern"); it != schema.end()) {
      if (!it->is_string()) {
        problem(pointer, "'pattern' must be a string holding a regular expression, found " + it->dump());
      } else {
        try {
          std::regex(it->get<std::string>(), std::regex::ECMAScript);
        } catch (const std::regex_error& e) {
          problem(pointer, "'pattern' " + it->dump() + " is not a valid ECMAScript regular expression: " + e.what());
        }
      }
    }
    for (const char* key : {"description", "title"}) {
      if (auto it = schema.find(key); it != schema.end() && !it->is_string())
        problem(pointer, "'" + std::string(key) + "' must be a string, found " + it->dump());
    }
    // Values are only checked against a schema that is itself sound.
    if (problems_.size() == before) {
      if (auto it = schema.find("default"); it != schema.end()) check_value(*it, schema, pointer, "default");
      if (auto it = schema.find("enum"); it != schema.end()) {
        json bare = schema;
        bare.erase("enum");
        bare.erase("default");
        for (const auto& v : *it) check_value(v, bare, pointer, "enum value");
      }
    }
  }

  std::vector<std::string> check_type(const json& schema, const std::string& pointer) {
    auto it = schema.find("type");
    if (it == schema.end()) return {};
    std::vector<std::string> types;
    const auto known = [&](const json& t) {
      if (t.is_string() && std::find(type_names.begin(), type_names.end(), t.get<std::string>()) != type_names.end())
        return true;
      std::string message = "'type' " + t.dump() + " is not a type";
      if (t.is_string())
        if (auto guess = nearest(t.get<std::string>(), type_names)) message += "; did you mean '" + *guess + "'?";
      problem(pointer, message + " (valid: " + detail::join(type_names) + ")");
      return false;
    };
    if (it->is_array()) {
      if (it->empty()) problem(pointer, "'type' is an empty list; give at least one of " + detail::join(type_names));
      for (const auto& t : *it) {
        if (!known(t)) continue;
        if (std::find(types.begin(), types.end(), t.get<std::string>()) != types.end())
          problem(pointer, "'type' lists " + t.dump() + " twice");
        else
          types.push_back(t.get<std::string>());
      }
    } else if (known(*it)) {
      types.push_back(it->get<std::string>());
    }
    return types;
  }

  void check_applicability(const json& schema, const std::string& pointer, const std::vector<std::string>& types) {
    if (types.empty()) return;
    for (const auto& [keyword, about] : keyword_types) {
      if (!schema.contains(keyword)) continue;
      const bool applies = std::any_of(types.begin(), types.end(), [&about = about](const std::string& t) {
        return t == about || (about == "number" && t == "integer");
      });
      if (!applies)
        problem(pointer, "'" + keyword + "' constrains " + (about == "number" ? "number" : about) +
                             " values, but the type is " + schema["type"].dump() + "; it would never apply");
    }
  }

  void check_required(const json& schema, const json& required, const std::string& pointer) {
    if (!required.is_array()) {
      problem(pointer, "'required' must be an array of property names, found " + required.dump());
      return;
    }
    std::set<std::string> seen;
    const json* properties = schema.contains("properties") ? &schema["properties"] : nullptr;
    const auto additional = schema.find("additionalProperties");
    const bool closed = additional != schema.end() && additional->is_boolean() && !additional->get<bool>();
    for (const auto& r : required) {
      if (!r.is_string()) {
        problem(pointer, "'required' must list property names (strings), found " + r.dump());
        continue;
      }
      const std::string& name = r.get_ref<const std::string&>();
      if (!seen.insert(name).second) problem(pointer, "'required' lists '" + name + "' twice");
      if (closed && !(properties && properties->is_object() && properties->contains(name)))
        problem(pointer, "'required' names '" + name +
                             "', which is not among the properties while additionalProperties is false; "
                             "no config could satisfy it");
    }
  }

  void check_order(const json& schema, const std::string& pointer, const char* low, const char* high) {
    const auto l = schema.find(low);
    const auto h = schema.find(high);
    if (l != schema.end() && h != schema.end() && l->is_number() && h->is_number() && l->get<double>() > h->get<double>())
      problem(pointer, "'" + std::string(low) + "' " + l->dump() + " is greater than '" + high + "' " + h->dump() +
                           "; no value could satisfy both");
  }

  void check_value(const json& value, const json& schema, const std::string& pointer, const std::string& what) {
    detail::ConfigValidator validator(
        "", [&](const std::string& path) { return path.empty() ? what : what + " '" + path + "'"; }, "value", true);
    validator.validate(detail::to_yaml(value), schema, "", {});
    for (const auto& d : validator.diagnostics()) problem(pointer, what + " " + value.dump() + " is invalid: " + d.message);
  }

  std::vector<std::string> problems_;
};

}  // namespace

std::vector<std::string> check_schema(const nlohmann::json& schema) { return SchemaChecker().run(schema); }

nlohmann::json validate_config(const YAML::Node& config, const nlohmann::json& schema, const Location& config_where,
                               std::string_view module_name) {
  const std::string module = detail::quote(module_name);
  if (auto problems = check_schema(schema); !problems.empty()) {
    std::vector<Diagnostic> diagnostics;
    for (auto& p : problems)
      diagnostics.push_back({config_where, "module " + module + ": the plugin's config schema is malformed (a fault "
                                           "of the plugin, not of the manifest): " + p});
    throw ManifestError(std::move(diagnostics));
  }
  detail::ConfigValidator validator(
      config_where.file,
      [&](const std::string& path) { return "module " + module + " config" + (path.empty() ? "" : " " + detail::quote(path)); },
      "config");
  // No config block means an empty one: the schema's required keys and defaults still apply.
  const YAML::Node node = config.IsDefined() && !config.IsNull() ? config : YAML::Node(YAML::NodeType::Map);
  nlohmann::json result = validator.validate(node, schema, "", config_where);
  if (!validator.diagnostics().empty()) {
    std::vector<Diagnostic> diagnostics = validator.diagnostics();
    detail::sort_by_place(diagnostics);
    throw ManifestError(std::move(diagnostics));
  }
  return result;
}

}  // namespace sfc::manifest
