// Every class of manifest error, with its exact place and what it says.
#include <gtest/gtest.h>

#include "diagnostics_matchers.hpp"
#include "sfc/manifest/config_schema.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::manifest {
namespace {

using testing::has_diagnostic;
using testing::manifest_errors;

TEST(ManifestErrors, MisspeltModuleKeySuggestsTheNearest) {
  const auto d = manifest_errors(R"(brick: demo
modules:
  - name: ticker
    kind: sensor
    plugin: ticker
  - name: stats
    inptus:
      x: ticker.out
    kind: fusion
    plugin: stats
)");
  ASSERT_EQ(d.size(), 1u) << testing::dump(d);
  EXPECT_EQ(d[0].to_string(),
            "demo.yaml:7:5: unknown key 'inptus' in module 'stats'; did you mean 'inputs'? "
            "Valid keys: name, kind, plugin, sha256, inputs, config");
}

TEST(ManifestErrors, UnknownKeysEverywhere) {
  const auto d = manifest_errors(R"(brick: demo
modles: []
supervision: { watchdog: 1, restrat_max: 3 }
modules:
  - name: a
    kind: sensor
    plugin: p
  - name: b
    kind: fusion
    plugin: q
    inputs:
      x: { from: a.out, polcy: block }
      y: { from: a.out, zzz: 1 }
)");
  EXPECT_TRUE(has_diagnostic(d, 2, 1, {"unknown key 'modles' at the top level; did you mean 'modules'?",
                                       "Valid keys: brick, plugin_paths, health_period, supervision, modules"}));
  EXPECT_TRUE(has_diagnostic(d, 3, 29, {"unknown key 'restrat_max' in 'supervision'; did you mean 'restart_max'?",
                                        "Valid keys: watchdog, restart_initial, restart_max, max_restarts"}));
  EXPECT_TRUE(has_diagnostic(d, 12, 25, {"unknown key 'polcy' in input 'x' of module 'b'; did you mean 'policy'?",
                                         "Valid keys: from, policy, capacity"}));
  EXPECT_TRUE(has_diagnostic(d, 13, 25, {"unknown key 'zzz' in input 'y' of module 'b'. Valid keys: from, policy, capacity"}));
  EXPECT_EQ(d.size(), 4u) << testing::dump(d);
}

TEST(ManifestErrors, DuplicateKeysAreReportedNotSilentlyMerged) {
  const auto d = manifest_errors(R"(brick: demo
brick: other
modules:
  - name: a
    kind: sensor
    kind: fusion
    plugin: p
  - name: b
    kind: fusion
    plugin: q
    inputs:
      x: a.out
      x: a.other
)");
  EXPECT_TRUE(has_diagnostic(d, 2, 1, {"duplicate key 'brick' at the top level (first at line 1, column 1)"}));
  EXPECT_TRUE(has_diagnostic(d, 6, 5, {"duplicate key 'kind' in module 'a' (first at line 5, column 5)"}));
  EXPECT_TRUE(has_diagnostic(d, 13, 7, {"duplicate key 'x' in the inputs of module 'b' (first at line 12, column 7)"}));
  EXPECT_EQ(d.size(), 3u) << testing::dump(d);
}

TEST(ManifestErrors, WrongTypesQuoteWhatWasFound) {
  const auto d = manifest_errors(R"(brick: [demo]
plugin_paths: plugins
health_period: soon
supervision: [1, 2]
modules:
  - name: a
    kind: [sensor]
    plugin: {x: 1}
    inputs: [a.out]
    config: [1, 2]
  - name: b
    kind: fusion
    plugin: q
    inputs:
      x: { from: a.out, capacity: lots }
      y: [a.out]
)");
  EXPECT_TRUE(has_diagnostic(d, 1, 8, {"'brick' must be the brick id", "found a list"}));
  EXPECT_TRUE(has_diagnostic(d, 2, 15, {"'plugin_paths' must be a list of directories", "found 'plugins'"}));
  EXPECT_TRUE(has_diagnostic(d, 3, 16, {"'health_period' must be a number of seconds, found 'soon'"}));
  EXPECT_TRUE(has_diagnostic(d, 4, 14, {"'supervision' must be a map", "found a list"}));
  EXPECT_TRUE(has_diagnostic(d, 7, 11, {"module 'a' key 'kind' must be one of sensor, fusion, comms; found a list"}));
  EXPECT_TRUE(has_diagnostic(d, 8, 13, {"module 'a' key 'plugin' must be a plugin name", "found a map"}));
  EXPECT_TRUE(has_diagnostic(d, 9, 13, {"module 'a' key 'inputs' must be a map from input port to source", "found a list"}));
  EXPECT_TRUE(has_diagnostic(d, 10, 13, {"module 'a' key 'config' must be a map", "found a list"}));
  EXPECT_TRUE(has_diagnostic(d, 15, 35, {"input 'x' of module 'b' key 'capacity' must be a whole number of frames",
                                         "1 <= capacity <= 1048576", "found 'lots'"}));
  EXPECT_TRUE(has_diagnostic(d, 16, 10, {"input 'y' of module 'b' must be a source 'module.port' or a map", "found a list"}));
  EXPECT_EQ(d.size(), 10u) << testing::dump(d);
}

TEST(ManifestErrors, ValuesOutOfRange) {
  const auto d = manifest_errors(R"(brick: "demo 01"
health_period: -1
supervision: { watchdog: 0, restart_initial: 2, restart_max: 1, max_restarts: 2.5 }
modules:
  - name: Stats
    kind: fuson
    plugin: p
    sha256: abc
  - name: brick
    kind: sensor
    plugin: ""
    sha256: 0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdeg
  - name: c
    kind: comms
    plugin: r
    inputs:
      x: { from: Stats.out, policy: drop_oldest, capacity: 0 }
      "a.b": Stats.out
)");
  EXPECT_TRUE(has_diagnostic(d, 1, 8, {"brick id 'demo 01' is invalid; expected the brick id: 1 to 63 characters"}));
  EXPECT_TRUE(has_diagnostic(d, 2, 16, {"health_period = -1. Violated constraint: health_period >= 0"}));
  EXPECT_TRUE(has_diagnostic(d, 3, 26, {"supervision.watchdog = 0. Violated constraint: supervision.watchdog > 0"}));
  EXPECT_TRUE(has_diagnostic(d, 3, 62, {"supervision.restart_max = 1. Violated constraint: supervision.restart_max >= "
                                        "supervision.restart_initial (2)"}));
  EXPECT_TRUE(has_diagnostic(d, 3, 79, {"'max_restarts' must be a whole number of restarts", "found '2.5'"}));
  EXPECT_TRUE(has_diagnostic(d, 5, 11, {"module name 'Stats' is invalid; expected a lower-case letter"}));
  EXPECT_TRUE(has_diagnostic(d, 6, 11, {"module 'Stats' has unknown kind 'fuson'; did you mean 'fusion'? "
                                        "Valid kinds: sensor, fusion, comms"}));
  EXPECT_TRUE(has_diagnostic(d, 8, 13, {"module 'Stats' sha256 'abc' has 3 digits; expected the plugin file's SHA-256 as 64"}));
  EXPECT_TRUE(has_diagnostic(d, 9, 11, {"module name 'brick' is reserved for the host"}));
  EXPECT_TRUE(has_diagnostic(d, 11, 13, {"module 'brick' key 'plugin' must be a plugin name", "found ''"}));
  EXPECT_TRUE(has_diagnostic(d, 12, 13, {"has a non-hexadecimal character 'g' at position 64"}));
  EXPECT_TRUE(has_diagnostic(d, 17, 37, {"input 'x' of module 'c' has unknown queue policy 'drop_oldest'; "
                                         "did you mean 'drop-oldest'? Valid policies: block, drop-oldest"}));
  EXPECT_TRUE(has_diagnostic(d, 17, 60, {"input 'x' of module 'c' capacity = 0. Violated constraint: 1 <= capacity <= 1048576"}));
  EXPECT_TRUE(has_diagnostic(d, 18, 7, {"module 'c' input port name 'a.b' is invalid"}));
  EXPECT_EQ(d.size(), 14u) << testing::dump(d);
}

TEST(ManifestErrors, MissingRequiredKeys) {
  const auto top = manifest_errors("plugin_paths: [p]\n");
  EXPECT_TRUE(has_diagnostic(top, 1, 1, {"missing required key 'brick' at the top level"}));
  EXPECT_TRUE(has_diagnostic(top, 1, 1, {"missing required key 'modules' at the top level"}));
  EXPECT_EQ(top.size(), 2u) << testing::dump(top);

  const auto d = manifest_errors(R"(brick: demo
modules:
  - kind: sensor
    plugin: p
  - name: b
  - name: c
    kind: fusion
    plugin: q
    inputs:
      x: { policy: block }
)");
  EXPECT_TRUE(has_diagnostic(d, 3, 5, {"module #1 is missing required key 'name'"}));
  EXPECT_TRUE(has_diagnostic(d, 5, 5, {"module 'b' is missing required key 'kind' (one of sensor, fusion, comms)"}));
  EXPECT_TRUE(has_diagnostic(d, 5, 5, {"module 'b' is missing required key 'plugin'"}));
  EXPECT_TRUE(has_diagnostic(d, 10, 10, {"input 'x' of module 'c' is missing required key 'from'"}));
  EXPECT_EQ(d.size(), 4u) << testing::dump(d);
}

TEST(ManifestErrors, EmptyAndNonMapManifests) {
  const auto empty = manifest_errors("");
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_EQ(empty[0].to_string(), "demo.yaml:1:1: the manifest is empty; expected a map with keys brick, plugin_paths, "
                                  "health_period, supervision, modules (brick and modules are required)");
  EXPECT_TRUE(has_diagnostic(manifest_errors("# nothing\n- a\n- b\n"), 2, 1, {"a manifest must be a map", "found a list"}));
  EXPECT_TRUE(has_diagnostic(manifest_errors("brick: a\nmodules: []\n"), 2, 10,
                             {"'modules' must be a non-empty list of modules", "found an empty list"}));
  EXPECT_TRUE(has_diagnostic(manifest_errors("brick: a\nmodules:\n  - ticker\n"), 3, 5,
                             {"module #1 must be a map with keys name, kind, plugin", "found 'ticker'"}));
  const auto two = manifest_errors("brick: a\nmodules: [{name: a, kind: sensor, plugin: p}]\n---\nbrick: b\n");
  EXPECT_TRUE(has_diagnostic(two, 3, 1, {"a manifest is a single YAML document, but a second one starts here"}));
  EXPECT_EQ(two.size(), 1u) << testing::dump(two);
}

TEST(ManifestErrors, YamlSyntaxErrorKeepsTheParsersPlace) {
  const auto d = manifest_errors("brick: demo\nmodules: [\n  {name: a,\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where.file, "demo.yaml");
  EXPECT_GT(d[0].where.line, 0);
  EXPECT_NE(d[0].message.find("YAML syntax error: "), std::string::npos);

  // yaml-cpp 0.7 would return empty documents forever after a stray ',' at the start.
  const auto comma = manifest_errors(",brick: demo\n");
  ASSERT_EQ(comma.size(), 1u) << testing::dump(comma);
  EXPECT_EQ(comma[0].to_string(), "demo.yaml:1:1: YAML syntax error: unexpected ','");

  // yaml-cpp reports "illegal map value" at 0-based (0, 8), the second ':'; shown 1-based.
  const auto value = manifest_errors("brick: a: b\n");
  ASSERT_EQ(value.size(), 1u);
  EXPECT_EQ(value[0].to_string(), "demo.yaml:1:9: YAML syntax error: illegal map value");
}

TEST(ManifestErrors, BadReferences) {
  const auto d = manifest_errors(R"(brick: demo
modules:
  - name: ticker
    kind: sensor
    plugin: t
  - name: stats
    kind: fusion
    plugin: s
    inputs:
      a: tickr.samples
      b: stats.summary
      c: brick.status
      d: ticker
      e: { from: ticker. }
      f: nobody.x
)");
  EXPECT_TRUE(has_diagnostic(d, 10, 10, {"input 'a' of module 'stats' reads from unknown module 'tickr'; "
                                         "did you mean 'ticker'? Modules: ticker, stats"}));
  EXPECT_TRUE(has_diagnostic(d, 11, 10, {"input 'b' of module 'stats' reads from 'stats.summary', the module's own "
                                         "output; a module cannot feed itself"}));
  EXPECT_TRUE(has_diagnostic(d, 12, 10, {"input 'c' of module 'stats' reads from 'brick.status', but the host offers "
                                         "only 'brick.health'"}));
  EXPECT_TRUE(has_diagnostic(d, 13, 10, {"input 'd' of module 'stats' reads from 'ticker', which is not a port "
                                         "reference; expected 'module.port'"}));
  EXPECT_TRUE(has_diagnostic(d, 14, 18, {"input 'e' of module 'stats' reads from 'ticker.', which is not a port reference"}));
  EXPECT_TRUE(has_diagnostic(d, 15, 10, {"input 'f' of module 'stats' reads from unknown module 'nobody'. Modules: "}));
  EXPECT_EQ(d.size(), 6u) << testing::dump(d);
}

TEST(ManifestErrors, DuplicateModuleNames) {
  const auto d = manifest_errors(R"(brick: demo
modules:
  - {name: a, kind: sensor, plugin: p}
  - {name: a, kind: fusion, plugin: q}
)");
  ASSERT_EQ(d.size(), 1u) << testing::dump(d);
  EXPECT_EQ(d[0].to_string(), "demo.yaml:4:12: duplicate module name 'a' (first defined at line 3, column 12); "
                              "module names must be unique");
}

TEST(ManifestErrors, DependencyCyclesAreNamed) {
  const auto d = manifest_errors(R"(brick: demo
modules:
  - name: src
    kind: sensor
    plugin: s
  - name: a
    kind: fusion
    plugin: f
    inputs: { raw: src.out, back: c.out }
  - name: b
    kind: fusion
    plugin: f
    inputs: { in: a.out }
  - name: c
    kind: fusion
    plugin: f
    inputs: { in: b.out }
  - name: x
    kind: comms
    plugin: x
    inputs: { one: y.out }
  - name: y
    kind: comms
    plugin: y
    inputs: { two: x.out }
)");
  // Data flows a -> b -> c -> a. Walking upstream from a (a, c, b) the loop closes at b's input from a.
  EXPECT_TRUE(has_diagnostic(d, 13, 19, {"dependency cycle: a -> b -> c -> a"}));
  EXPECT_TRUE(has_diagnostic(d, 25, 20, {"dependency cycle: x -> y -> x"}));
  EXPECT_EQ(d.size(), 2u) << testing::dump(d);
}

TEST(ManifestErrors, SensorWithInputsIsAllowed) {
  EXPECT_NO_THROW(parse_manifest_text(R"(brick: demo
modules:
  - {name: clock, kind: sensor, plugin: c}
  - {name: cam, kind: sensor, plugin: v, inputs: {trigger: clock.tick}}
)", "demo.yaml", "/"));
}

TEST(ManifestErrors, QuotedNumbersAreNotNumbers) {
  EXPECT_TRUE(has_diagnostic(manifest_errors("brick: a\nhealth_period: \"2\"\nmodules: [{name: a, kind: sensor, plugin: p}]\n"),
                             2, 16, {"'health_period' must be a number of seconds, found '2'"}));
}

TEST(ManifestErrors, ManyErrorsInOneFileAreAllReported) {
  const auto d = manifest_errors(R"(brick: demo
health_period: -2
modules:
  - name: ticker
    kind: sensr
    plugin: t
    colour: red
  - name: stats
    kind: fusion
    plugin: s
    inputs:
      x: tick.samples
)");
  EXPECT_TRUE(has_diagnostic(d, 2, 16, {"health_period = -2"}));
  EXPECT_TRUE(has_diagnostic(d, 5, 11, {"unknown kind 'sensr'; did you mean 'sensor'?"}));
  EXPECT_TRUE(has_diagnostic(d, 7, 5, {"unknown key 'colour' in module 'ticker'. Valid keys:"}));
  EXPECT_TRUE(has_diagnostic(d, 12, 10, {"unknown module 'tick'; did you mean 'ticker'?"}));
  EXPECT_EQ(d.size(), 4u) << testing::dump(d);
  try {
    parse_manifest_text("brick: demo\nhealth_period: -2\nmodules:\n  - {name: a, kind: sensr, plugin: t}\n", "x.yaml", "/");
    FAIL() << "expected a ManifestError";
  } catch (const ManifestError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("x.yaml:2:16: health_period = -2"), std::string::npos) << what;
    EXPECT_NE(what.find("\nx.yaml:4:21: module 'a' has unknown kind 'sensr'"), std::string::npos) << what;
  }
}

// Text that is not UTF-8 is refused where it stands, whatever kind of bad sequence it is; the
// message shows the valid part before it and never the bad bytes themselves.
TEST(ManifestErrors, TextThatIsNotUtf8IsPlacedAndNamed) {
  const std::string head = "brick: demo\nmodules:\n  - name: ticker\n    kind: sensor\n    plugin: ticker\n";
  struct Case {
    const char* bytes;
    const char* hex;
    const char* what;
  };
  for (const Case& c : {Case{"\xFF", "0xFF", "a byte that is never UTF-8"},
                        Case{"\x80", "0x80", "a stray continuation byte"},
                        Case{"\xC0\xAF", "0xC0", "an overlong form of '/'"},
                        Case{"\xED\xA0\x80", "0xED", "a UTF-16 surrogate"},
                        Case{"\xF4\x90\x80\x80", "0xF4", "a code point past U+10FFFF"},
                        Case{"\xE2\x82", "0xE2", "a sequence cut short"}}) {
    const std::string yaml = head + "    config: {scene: \"caf" + c.bytes + "\", rate: 5}\n";
    const auto d = testing::manifest_errors(yaml);
    EXPECT_TRUE(testing::has_diagnostic(d, 6, 21, {"invalid UTF-8 in the text 'caf...': its byte 4 is " +
                                                   std::string(c.hex) + ", which does not begin a valid UTF-8 sequence",
                                                   "must be UTF-8"}))
        << c.what << "\n" << testing::dump(d);
    EXPECT_EQ(d.size(), 1u) << testing::dump(d);
    EXPECT_EQ(d[0].message.find(c.bytes), std::string::npos) << "the bad bytes are not echoed";
  }
  // In a key, and in a plain value: the place is the key's or the value's.
  auto d = testing::manifest_errors(head + "    config:\n      sc\xFEne: x\n      other: ab\xFF\n");
  EXPECT_TRUE(testing::has_diagnostic(d, 7, 7, {"invalid UTF-8 in the text 'sc...': its byte 3 is 0xFE"})) << testing::dump(d);
  EXPECT_TRUE(testing::has_diagnostic(d, 8, 14, {"invalid UTF-8 in the text 'ab...': its byte 3 is 0xFF"})) << testing::dump(d);
}

TEST(ManifestErrors, Utf8TextPassesAndBytesInCommentsAreNotJudged) {
  const std::string yaml = "brick: demo  # caf\xE9, written in Latin-1\nmodules:\n  - name: ticker\n"
                           "    kind: sensor\n    plugin: ticker\n"
                           "    config: {label: \"caf\xC3\xA9 \xE6\x97\xA5\xE6\x9C\xAC \xF0\x9F\x9A\x97\"}\n";
  const Manifest m = parse_manifest_text(yaml, "demo.yaml", "/bricks");
  const nlohmann::json schema = nlohmann::json::parse(R"({"type": "object", "properties": {"label": {"type": "string", "maxLength": 10}}})");
  const nlohmann::json config = validate_config(m.modules[0].config, schema, m.modules[0].config_where, "ticker");
  EXPECT_EQ(config["label"], "caf\xC3\xA9 \xE6\x97\xA5\xE6\x9C\xAC \xF0\x9F\x9A\x97");
  EXPECT_NO_THROW((void)config.dump());
}

}  // namespace
}  // namespace sfc::manifest
