// Fuzz harness: a plugin's config schema (check_schema) and, when the schema passes, a config
// validated against it (validate_config) and serialized as the plugin would receive it. The input is
// the schema's JSON, then a line "==> config.yaml <==" and the config block as YAML. Bad schemas are
// problems in a list, bad configs a ManifestError; nothing else may escape.
#include <cstdint>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "fuzz_support.hpp"
#include "sfc/manifest/config_schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto files = sfc::fuzz::split_files(data, size, "schema.json");
  std::string schema_text, config_text;
  for (const auto& f : files) {
    if (f.name == "schema.json") schema_text = f.bytes;
    if (f.name == "config.yaml") config_text = f.bytes;
  }
  // A plugin's schema is JSON text in its descriptor; the host parses it with nlohmann (bad JSON is
  // the loader's error, outside this harness).
  const nlohmann::json schema = nlohmann::json::parse(schema_text, nullptr, /*allow_exceptions=*/false);
  if (schema.is_discarded()) return 0;
  if (!sfc::manifest::check_schema(schema).empty()) return 0;
  // The manifest reader refuses text that is not UTF-8 before any config reaches the validator.
  try {
    (void)nlohmann::json(config_text).dump();
  } catch (const nlohmann::json::type_error&) {
    return 0;
  }
  YAML::Node config;
  try {
    config = YAML::Load(config_text);
  } catch (const YAML::Exception&) {
    return 0;  // the manifest reader reports YAML syntax errors; that is fuzz_manifest's part
  }
  if (!config.IsMap() && !config.IsNull()) return 0;  // the reader refuses any other config block
  try {
    const nlohmann::json result = sfc::manifest::validate_config(config, schema, {"fuzz.yaml", 1, 1}, "fuzzed");
    (void)result.dump();
  } catch (const sfc::manifest::ManifestError&) {
  }
  return 0;
}
