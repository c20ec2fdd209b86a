// Validating a module's config block against the JSON schema its plugin declares.
//
// Plugins describe their config with a subset of JSON Schema (see docs/manifest.md, "Config schemas").
// The validator walks the YAML node itself rather than a JSON copy, so every violation carries the
// manifest's line and column. YAML scalars are untyped text; they are converted by the type the schema
// expects ("100" is an integer where the schema says integer, a string where it says string; a quoted
// "100" is always a string). The result is the config as JSON with the schema's defaults filled in,
// ready to hand to the plugin.
//
//   const ModuleSpec& m = *manifest.find("stats");
//   nlohmann::json schema = nlohmann::json::parse(descriptor->config_schema);
//   if (auto problems = check_schema(schema); !problems.empty()) { /* the plugin's fault */ }
//   nlohmann::json config = validate_config(m.config, schema, m.config_where, m.name);
//   // throws ManifestError: "brick.yaml:12:14: module 'stats' config 'window' = -3.
//   //                        Violated constraint: window >= 1"
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "sfc/manifest/diagnostic.hpp"

namespace sfc::manifest {

// Validates `config` (a YAML map, or a null node when the module has no config block, which counts as
// an empty map) against `schema`. `config_where` is where the config block is (or the module, if it has
// none); its file names the manifest in every diagnostic. Returns the config as JSON with defaults
// filled in, also inside nested objects; throws ManifestError listing every violation. A malformed
// schema is reported as a ManifestError too, naming the module and the problem in the schema.
nlohmann::json validate_config(const YAML::Node& config, const nlohmann::json& schema,
                               const Location& config_where, std::string_view module_name);

// Checks that a schema is itself well-formed and stays within the supported subset (a keyword the host
// does not implement is a problem, not something to ignore). Returns the problems, each naming the
// place in the schema as a JSON pointer ("/properties/window: 'minimum' must be a number, found \"1\"");
// empty if the schema is fine. Defaults are checked against the schema they sit in.
std::vector<std::string> check_schema(const nlohmann::json& schema);

}  // namespace sfc::manifest
