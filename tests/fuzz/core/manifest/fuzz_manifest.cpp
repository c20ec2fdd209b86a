// Fuzz harness: a brick manifest as `sfc-brick validate` reads it (parse_manifest_text), then each
// module's config validated against a plugin schema (validate_config) and serialized to the JSON the
// plugin receives. A ManifestError is the documented outcome for bad input; anything else escaping,
// a config that cannot be serialized included, is a bug.
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sfc/manifest/config_schema.hpp"
#include "sfc/manifest/manifest.hpp"

namespace {

// Two schemas in the style of the shipped plugins' (every keyword of the subset appears): a closed
// one with typed, bounded properties and one that lets unknown keys through, read as YAML reads them.
const nlohmann::json& closed_schema() {
  static const nlohmann::json schema = nlohmann::json::parse(R"({
    "type": "object", "additionalProperties": false, "required": ["scene"],
    "properties": {
      "scene": {"type": "string", "format": "path", "minLength": 1, "description": "scene file"},
      "calibration": {"type": "string", "format": "path"},
      "realtime": {"type": "boolean", "default": true},
      "passes": {"type": "integer", "minimum": 0, "maximum": 1000000, "default": 1},
      "loop": {"type": "boolean", "default": false},
      "rate": {"type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 1e6, "default": 500},
      "mode": {"type": "string", "enum": ["fast", "slow", "exact"], "default": "fast"},
      "name": {"type": "string", "pattern": "^[a-z][a-z0-9_-]{0,30}$", "maxLength": 31},
      "seed": {"type": ["integer", "null"], "default": null},
      "window": {"type": "array", "items": {"type": "number", "minimum": -1, "maximum": 1}, "minItems": 2, "maxItems": 4},
      "filter": {"type": "object", "properties": {"order": {"type": "integer", "default": 2},
                                                  "paths": {"type": "array", "items": {"type": "string", "format": "path"}}}}
    }})");
  return schema;
}

const nlohmann::json& open_schema() {
  static const nlohmann::json schema = nlohmann::json::parse(R"({
    "type": "object",
    "properties": {
      "domain": {"type": "integer", "minimum": 0, "maximum": 232, "default": 0},
      "dds_config": {"type": "string", "format": "path"},
      "vehicle_id": {"type": "string", "minLength": 1, "maxLength": 63},
      "routes": {"type": "object", "additionalProperties": {
        "type": "object", "additionalProperties": false,
        "properties": {"partitions": {"type": "array", "items": {"type": "string"}, "minItems": 1},
                       "history": {"type": "integer", "minimum": 1, "default": 8}}}}
    }})");
  return schema;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  sfc::manifest::Manifest manifest;
  try {
    manifest = sfc::manifest::parse_manifest_text(text, "fuzz.yaml", "/nonexistent");
  } catch (const sfc::manifest::ManifestError&) {
    return 0;
  }
  std::size_t index = 0;
  for (const auto& module : manifest.modules) {
    const nlohmann::json& schema = index++ % 2 == 0 ? closed_schema() : open_schema();
    try {
      const nlohmann::json config = sfc::manifest::validate_config(module.config, schema, module.config_where, module.name);
      (void)config.dump();  // what the host hands the plugin; throws on text that is not UTF-8
    } catch (const sfc::manifest::ManifestError&) {
    }
  }
  return 0;
}
