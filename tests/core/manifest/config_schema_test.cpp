// Validating module configs against plugin schemas: conversions, defaults, and every constraint with
// the exact place of the offending value.
#include <gtest/gtest.h>

#include "diagnostics_matchers.hpp"
#include "sfc/manifest/config_schema.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::manifest {
namespace {

using nlohmann::json;
using testing::has_diagnostic;

const json stats_schema = json::parse(R"({
  "type": "object",
  "additionalProperties": false,
  "required": ["window"],
  "properties": {
    "window":  {"type": "integer", "minimum": 1, "description": "samples per statistic"},
    "gain":    {"type": "number", "exclusiveMinimum": 0, "maximum": 10, "default": 1.5},
    "mode":    {"type": "string", "enum": ["fast", "slow"], "default": "fast"},
    "label":   {"type": "string", "minLength": 3, "maxLength": 8, "pattern": "^[a-z]+$"},
    "verbose": {"type": "boolean", "default": false},
    "weights": {"type": "array", "items": {"type": "number", "minimum": 0}, "minItems": 2, "maxItems": 4},
    "filter":  {"type": "object", "additionalProperties": false, "properties": {
                  "order":  {"type": "integer", "default": 2, "minimum": 1, "maximum": 8},
                  "cutoff": {"type": "number", "default": 0.25},
                  "stage":  {"type": "object", "properties": {"taps": {"type": "integer", "default": 5}}}}},
    "extra":   {"type": "object", "additionalProperties": {"type": "integer"}}
  }
})");

// A manifest whose module 'stats' has the given config lines (each indented under `config:`, which
// sits on line 6, so the first config line is line 7).
std::string manifest_with_config(const std::string& config_lines) {
  return "brick: demo\nmodules:\n  - name: stats\n    kind: fusion\n    plugin: s\n    config:\n" + config_lines;
}

json validate(const std::string& manifest_text, const json& schema = stats_schema) {
  const Manifest m = parse_manifest_text(manifest_text, "demo.yaml", "/");
  const ModuleSpec& stats = *m.find("stats");
  return validate_config(stats.config, schema, stats.config_where, stats.name);
}

std::vector<Diagnostic> violations(const std::string& manifest_text, const json& schema = stats_schema) {
  return testing::diagnostics_of([&] { validate(manifest_text, schema); });
}

TEST(ConfigSchema, DefaultsAreFilledInIncludingNestedObjects) {
  const json config = validate(manifest_with_config("      window: 10\n"));
  EXPECT_EQ(config, json::parse(R"({"window": 10, "gain": 1.5, "mode": "fast", "verbose": false,
                                    "filter": {"order": 2, "cutoff": 0.25, "stage": {"taps": 5}}})"))
      << config.dump();
  EXPECT_TRUE(config["window"].is_number_integer());

  const json partial = validate(manifest_with_config("      window: 10\n      filter: {order: 4, stage: {}}\n"));
  EXPECT_EQ(partial["filter"], json::parse(R"({"order": 4, "cutoff": 0.25, "stage": {"taps": 5}})")) << partial.dump();

  // A default that is itself an object gets its members' defaults too.
  const json schema = json::parse(R"({"type": "object", "properties": {
      "io": {"type": "object", "default": {"port": 7}, "properties": {
               "port": {"type": "integer"}, "host": {"type": "string", "default": "localhost"}}}}})");
  EXPECT_EQ(validate(manifest_with_config("      {}\n"), schema), json::parse(R"({"io": {"port": 7, "host": "localhost"}})"));
}

TEST(ConfigSchema, EveryConstraintViolatedIsReportedAtItsValue) {
  const auto d = violations(manifest_with_config(R"(      window: -3
      gain: 0
      label: ab
      weights: [1, -2]
      filter: {order: 9, ordr: 3}
      mode: fats
      verbose: yes
      extra: {a: 1, b: x}
      windw: 3
)"));
  EXPECT_TRUE(has_diagnostic(d, 7, 15, {"module 'stats' config 'window' = -3. Violated constraint: window >= 1"}));
  EXPECT_TRUE(has_diagnostic(d, 8, 13, {"module 'stats' config 'gain' = 0. Violated constraint: 0 < gain <= 10"}));
  EXPECT_TRUE(has_diagnostic(d, 9, 14, {"module 'stats' config 'label' = 'ab' is 2 characters long. "
                                        "Violated constraint: 3 <= length(label) <= 8"}));
  EXPECT_TRUE(has_diagnostic(d, 10, 20, {"module 'stats' config 'weights[1]' = -2. Violated constraint: weights[1] >= 0"}));
  EXPECT_TRUE(has_diagnostic(d, 11, 23, {"module 'stats' config 'filter.order' = 9. Violated constraint: 1 <= filter.order <= 8"}));
  EXPECT_TRUE(has_diagnostic(d, 11, 26, {"unknown key 'ordr' in module 'stats' config 'filter'; did you mean 'order'? "
                                         "Valid keys: cutoff, order, stage"}));
  EXPECT_TRUE(has_diagnostic(d, 12, 13, {"module 'stats' config 'mode' = 'fats'; did you mean 'fast'? Valid values: fast, slow"}));
  EXPECT_TRUE(has_diagnostic(d, 13, 16, {"module 'stats' config 'verbose' must be a boolean (true or false), found 'yes' "
                                         "(write true or false)"}));
  EXPECT_TRUE(has_diagnostic(d, 14, 24, {"module 'stats' config 'extra.b' must be an integer, found 'x'"}));
  EXPECT_TRUE(has_diagnostic(d, 15, 7, {"unknown key 'windw' in module 'stats' config; did you mean 'window'? "
                                        "Valid keys: extra, filter, gain, label, mode, verbose, weights, window"}));
  EXPECT_EQ(d.size(), 10u) << testing::dump(d);
  EXPECT_EQ(d[0].to_string(), "demo.yaml:7:15: module 'stats' config 'window' = -3. Violated constraint: window >= 1");
}

TEST(ConfigSchema, MoreBounds) {
  const auto d = violations(manifest_with_config(R"(      window: 1
      gain: 10.5
      label: abc1
      weights: [1]
      mode: medium
)"));
  EXPECT_TRUE(has_diagnostic(d, 8, 13, {"config 'gain' = 10.5. Violated constraint: 0 < gain <= 10"}));
  EXPECT_TRUE(has_diagnostic(d, 9, 14, {"config 'label' = 'abc1' does not match the pattern '^[a-z]+$'"}));
  EXPECT_TRUE(has_diagnostic(d, 10, 16, {"config 'weights' has 1 item. Violated constraint: 2 <= size(weights) <= 4"}));
  EXPECT_TRUE(has_diagnostic(d, 11, 13, {"config 'mode' = 'medium' is not one of the allowed values. Valid values: fast, slow"}));
  EXPECT_EQ(d.size(), 4u) << testing::dump(d);

  const json only_max = json::parse(R"({"properties": {"n": {"type": "integer", "exclusiveMaximum": 3}}})");
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      n: 3\n"), only_max), 7, 10,
                             {"config 'n' = 3. Violated constraint: n < 3"}));
  const json long_text = json::parse(R"({"properties": {"s": {"type": "string", "maxLength": 2}}})");
  // Length counts characters, not bytes: "äö" is two.
  EXPECT_NO_THROW(validate(manifest_with_config("      s: äö\n"), long_text));
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      s: äöü\n"), long_text), 7, 10,
                             {"is 3 characters long. Violated constraint: length(s) <= 2"}));
}

TEST(ConfigSchema, IntegerRejectsFractionsNumberAcceptsIntegers) {
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      window: 2.5\n")), 7, 15,
                             {"module 'stats' config 'window' must be an integer, found '2.5'"}));
  const json config = validate(manifest_with_config("      window: 0x10\n      gain: 2\n"));
  EXPECT_EQ(config["window"], 16);
  EXPECT_TRUE(config["gain"].is_number_float());
  EXPECT_DOUBLE_EQ(config["gain"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(validate(manifest_with_config("      window: 1\n      gain: 2.5e-1\n"))["gain"].get<double>(), 0.25);
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      window: 1\n      gain: .nan\n")), 8, 13,
                             {"config 'gain' must be a number, found '.nan'"}));
}

TEST(ConfigSchema, ScalarsConvertByTheExpectedType) {
  const json schema = json::parse(R"({"type": "object", "properties": {
      "name": {"type": "string"}, "flag": {"type": "boolean"}, "either": {"type": ["integer", "string"]},
      "maybe": {"type": ["null", "number"]}}})");
  const json config = validate(manifest_with_config("      name: 100\n      flag: True\n      either: auto\n      maybe:\n"), schema);
  EXPECT_EQ(config, json::parse(R"({"name": "100", "flag": true, "either": "auto", "maybe": null})")) << config.dump();
  EXPECT_EQ(validate(manifest_with_config("      either: 5\n      maybe: 1.5\n"), schema),
            json::parse(R"({"either": 5, "maybe": 1.5})"));
  // Quoting makes text: the user said so.
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      window: \"10\"\n")), 7, 15,
                             {"config 'window' must be an integer, found '10' (quoted, so it is text; remove the quotes)"}));
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      name: [a]\n"), schema), 7, 13,
                             {"config 'name' must be a string, found a list"}));
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      name:\n"), schema), 7, 7,
                             {"config 'name' must be a string, found an empty value"}));
}

TEST(ConfigSchema, WithoutTypesValuesAreReadAsYamlWould) {
  const json config = validate(manifest_with_config(R"(      a: 1
      b: 2.5
      c: true
      d: "7"
      e: [1, x]
      f: ~
      g: {h: -4}
)"), json::object());
  EXPECT_EQ(config, json::parse(R"({"a": 1, "b": 2.5, "c": true, "d": "7", "e": [1, "x"], "f": null, "g": {"h": -4}})"))
      << config.dump();
}

TEST(ConfigSchema, MissingRequiredKeysPointAtTheConfigOrTheModule) {
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      gain: 1\n")), 7, 7,
                             {"module 'stats' config is missing required key 'window' (samples per statistic)"}));
  // Without a config block the module's own entry is the place.
  const auto d = testing::diagnostics_of([] {
    const Manifest m = parse_manifest_text("brick: demo\nmodules:\n  - name: stats\n    kind: fusion\n    plugin: s\n",
                                           "demo.yaml", "/");
    validate_config(m.modules[0].config, stats_schema, m.modules[0].config_where, "stats");
  });
  EXPECT_TRUE(has_diagnostic(d, 3, 5, {"module 'stats' config is missing required key 'window'"}));
  EXPECT_EQ(d.size(), 1u) << testing::dump(d);

  const json nested = json::parse(R"({"properties": {"io": {"type": "object", "required": ["port"],
                                        "properties": {"port": {"type": "integer"}}}}})");
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      io:\n        host: x\n"), nested), 8, 9,
                             {"module 'stats' config 'io' is missing required key 'port'"}));
  // An optional object with required members is not made up from nothing.
  EXPECT_EQ(validate(manifest_with_config("      {}\n"), nested), json::object());
}

TEST(ConfigSchema, AdditionalPropertiesFalseWithoutPropertiesTakesNoKeys) {
  const json closed = json::parse(R"({"type": "object", "additionalProperties": false})");
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      x: 1\n"), closed), 7, 7,
                             {"unknown key 'x' in module 'stats' config, which takes no keys"}));
  // Open objects pass unknown keys through to the plugin.
  const json open = json::parse(R"({"type": "object", "properties": {"a": {"type": "integer"}}})");
  EXPECT_EQ(validate(manifest_with_config("      a: 1\n      b: two\n"), open), json::parse(R"({"a": 1, "b": "two"})"));
}

TEST(ConfigSchema, DuplicateConfigKeysAreErrors) {
  EXPECT_TRUE(has_diagnostic(violations(manifest_with_config("      window: 1\n      window: 2\n")), 8, 7,
                             {"duplicate key 'window' in module 'stats' config (first at line 7, column 7)"}));
}

TEST(ConfigSchema, MalformedSchemaIsThePluginsFault) {
  const auto d = violations(manifest_with_config("      window: 1\n"), json::parse(R"({"properties": {"window": {"minimun": 1}}})"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].to_string(), "demo.yaml:7:7: module 'stats': the plugin's config schema is malformed (a fault of the "
                              "plugin, not of the manifest): /properties/window: unknown keyword 'minimun'; did you "
                              "mean 'minimum'?");
}

}  // namespace
}  // namespace sfc::manifest
