// check_schema: a plugin's schema is checked before any config is judged by it.
#include <gtest/gtest.h>

#include "sfc/manifest/config_schema.hpp"

namespace sfc::manifest {
namespace {

using nlohmann::json;

std::vector<std::string> problems_of(const char* schema_text) { return check_schema(json::parse(schema_text)); }

::testing::AssertionResult has_problem(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems)
    if (p == text) return ::testing::AssertionSuccess();
  std::string all;
  for (const auto& p : problems) all += "  " + p + "\n";
  return ::testing::AssertionFailure() << "no problem \"" << text << "\"; got:\n" << all;
}

TEST(ManifestCheckSchema, WellFormedSchemasPass) {
  EXPECT_TRUE(problems_of("{}").empty());
  EXPECT_TRUE(problems_of(R"({
    "$schema": "https://json-schema.org/draft/2020-12/schema", "title": "ticker", "type": "object",
    "description": "a test plugin", "additionalProperties": false, "required": ["rate"],
    "properties": {
      "rate": {"type": "number", "exclusiveMinimum": 0, "maximum": 1e6, "default": 100},
      "mode": {"type": "string", "enum": ["a", "b"], "default": "a", "pattern": "^[ab]$", "minLength": 1},
      "list": {"type": "array", "items": {"type": "integer"}, "minItems": 0, "maxItems": 3, "default": [1, 2]},
      "any": {"type": ["string", "null"], "examples": ["x"]},
      "file": {"type": "string", "format": "path"}
    }})").empty());
}

TEST(ManifestCheckSchema, MalformedSchemasAreCaughtWithTheirPlace) {
  EXPECT_TRUE(has_problem(problems_of("[]"), "/: a schema must be a JSON object, found []"));
  EXPECT_TRUE(has_problem(problems_of(R"({"type": "float"})"),
                          "/: 'type' \"float\" is not a type (valid: object, array, string, number, integer, boolean, null)"));
  EXPECT_TRUE(has_problem(problems_of(R"({"type": "intger"})"),
                          "/: 'type' \"intger\" is not a type; did you mean 'integer'? (valid: object, array, string, "
                          "number, integer, boolean, null)"));
  EXPECT_TRUE(has_problem(problems_of(R"({"properties": {"a": {"minimun": 1}}})"),
                          "/properties/a: unknown keyword 'minimun'; did you mean 'minimum'?"));
  EXPECT_TRUE(has_problem(problems_of(R"({"properties": {"a/b": {"type": "integer", "minimum": "1"}}})"),
                          "/properties/a~1b: 'minimum' must be a number, found \"1\""));
  EXPECT_TRUE(has_problem(problems_of(R"({"type": "number", "exclusiveMinimum": true})"),
                          "/: 'exclusiveMinimum' must be a number, found true (the draft-04 boolean form is not "
                          "supported; give the bound)"));
  EXPECT_TRUE(has_problem(problems_of(R"({"oneOf": []})"),
                          "/: keyword 'oneOf' is not supported by the host's schema subset (supported: type, properties, "
                          "required, additionalProperties, default, enum, minimum, maximum, exclusiveMinimum, "
                          "exclusiveMaximum, minLength, maxLength, pattern, items, minItems, maxItems, description)"));
  EXPECT_TRUE(has_problem(problems_of(R"({"type": "string", "minimum": 1})"),
                          "/: 'minimum' constrains number values, but the type is \"string\"; it would never apply"));
  EXPECT_TRUE(has_problem(problems_of(R"({"minLength": -1})"), "/: 'minLength' must be a non-negative integer, found -1"));
  EXPECT_TRUE(has_problem(problems_of(R"({"minItems": 3, "maxItems": 2})"),
                          "/: 'minItems' 3 is greater than 'maxItems' 2; no value could satisfy both"));
  EXPECT_TRUE(has_problem(problems_of(R"({"required": "a"})"), "/: 'required' must be an array of property names, found \"a\""));
  EXPECT_TRUE(has_problem(problems_of(R"({"additionalProperties": false, "properties": {"a": {}}, "required": ["b"]})"),
                          "/: 'required' names 'b', which is not among the properties while additionalProperties is "
                          "false; no config could satisfy it"));
  EXPECT_TRUE(has_problem(problems_of(R"({"items": [{}, {}]})"),
                          "/: 'items' as a list of schemas (tuple form) is not supported; give one schema"));
  EXPECT_TRUE(has_problem(problems_of(R"({"enum": []})"), "/: 'enum' must be a non-empty array of values, found []"));
  EXPECT_TRUE(has_problem(problems_of(R"({"properties": 3})"),
                          "/: 'properties' must be an object mapping names to schemas, found 3"));
  EXPECT_TRUE(has_problem(problems_of(R"({"items": {"additionalProperties": 1}})"),
                          "/items: 'additionalProperties' must be a boolean or a schema, found 1"));
}

TEST(ManifestCheckSchema, InvalidPatternIsNamed) {
  const auto problems = problems_of(R"({"type": "string", "pattern": "([a-z"})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind("/: 'pattern' \"([a-z\" is not a valid ECMAScript regular expression: ", 0), 0u) << problems[0];
}

TEST(ManifestCheckSchema, DefaultsAndEnumValuesMustFitTheirSchema) {
  EXPECT_TRUE(has_problem(problems_of(R"({"properties": {"n": {"type": "integer", "minimum": 1, "default": 0}}})"),
                          "/properties/n: default 0 is invalid: default = 0. Violated constraint: value >= 1"));
  EXPECT_TRUE(has_problem(problems_of(R"({"properties": {"n": {"type": "integer", "default": 2.5}}})"),
                          "/properties/n: default 2.5 is invalid: default must be an integer, found '2.5'"));
  EXPECT_TRUE(has_problem(problems_of(R"({"properties": {"m": {"type": "string", "enum": ["a", 1]}}})"),
                          "/properties/m: enum value 1 is invalid: enum value must be a string, found '1'"));
  EXPECT_TRUE(has_problem(problems_of(R"({"type": "string", "enum": ["a", "b"], "default": "c"})"),
                          "/: default \"c\" is invalid: default = 'c' is not one of the allowed values. Valid values: a, b"));
  EXPECT_TRUE(problems_of(R"({"properties": {"s": {"type": "string", "default": "100"}}})").empty());
}

}  // namespace
}  // namespace sfc::manifest
