// Damaged manifests and configs: whatever the text, the reader either returns a manifest or throws a
// ManifestError whose every diagnostic has a place in the file; nothing else escapes, and nothing
// hangs (yaml-cpp's LoadAll ran out of memory on a stray leading ',', see ManifestErrors).
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "sfc/manifest/config_schema.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::manifest {
namespace {

const std::string seed_manifest = R"(brick: demo-01
plugin_paths: [plugins, /opt/x]
health_period: 1.0
supervision: { watchdog: 5.0, restart_initial: 0.1, restart_max: 10, max_restarts: 0 }
modules:
  - name: ticker
    kind: sensor
    plugin: ticker
    config: { rate: 100, mode: fast, nested: {a: [1, 2]} }
  - name: stats
    kind: fusion
    plugin: stats
    inputs:
      samples: ticker.samples
      other: { from: ticker.samples, policy: drop-oldest, capacity: 8 }
)";

const nlohmann::json schema = nlohmann::json::parse(R"({"type": "object", "properties": {
  "rate": {"type": "integer", "minimum": 1, "default": 5},
  "mode": {"enum": ["fast", "slow"]},
  "nested": {"type": "object", "additionalProperties": false,
             "properties": {"a": {"type": "array", "items": {"type": "number"}, "maxItems": 3}}}}})");

std::string mutate(std::string text, std::mt19937& rng) {
  static const std::string alphabet = " :-{}[],.\n#'\"&*!|>?%@`abcz019";
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = rng() % text.size();
    switch (rng() % 3) {
      case 0: text.erase(at, 1 + rng() % 3); break;
      case 1: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      default: text[at] = alphabet[rng() % alphabet.size()]; break;
    }
  }
  return text;
}

TEST(ManifestRobustness, MutatedManifestsFailOnlyWithPlacedDiagnostics) {
  std::mt19937 rng(20261213);
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::string text = mutate(seed_manifest, rng);
    try {
      const Manifest m = parse_manifest_text(text, "fuzz.yaml", "/b");
      ++parsed;
      for (const auto& module : m.modules) {
        try {
          validate_config(module.config, schema, module.config_where, module.name);
        } catch (const ManifestError& e) {
          ASSERT_FALSE(e.diagnostics().empty());
          for (const auto& d : e.diagnostics()) EXPECT_GT(d.where.line, 0) << d.to_string() << "\nin:\n" << text;
        }
      }
    } catch (const ManifestError& e) {
      ++rejected;
      ASSERT_FALSE(e.diagnostics().empty()) << text;
      for (const auto& d : e.diagnostics()) {
        EXPECT_EQ(d.where.file, "fuzz.yaml");
        EXPECT_GT(d.where.line, 0) << d.to_string() << "\nin:\n" << text;
        EXPECT_GT(d.where.column, 0) << d.to_string() << "\nin:\n" << text;
        EXPECT_FALSE(d.message.empty());
      }
    }
  }
  // Both outcomes occur, so the mutations exercise the checks rather than only the YAML parser.
  EXPECT_GT(parsed, 100);
  EXPECT_GT(rejected, 700);
}

// The mutation a user's editor or a bad copy makes: any byte, not only YAML's punctuation. Before the
// reader checked the text's encoding, a byte that is not UTF-8 inside a config string passed the
// reader and the validator and then aborted the host when the config was serialized for the plugin
// (an uncaught nlohmann::json type_error), in `sfc-brick validate` and in a SIGHUP reload alike.
TEST(ManifestRobustness, AnyByteMutationFailsWithPlacedDiagnosticsOrGivesSerializableConfigs) {
  std::mt19937 rng(20261218);
  int parsed = 0, rejected = 0, not_utf8 = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string text = seed_manifest;
    for (int e = 1 + static_cast<int>(rng() % 3); e > 0; --e) {
      const std::size_t at = rng() % text.size();
      const char byte = static_cast<char>(rng() % 256);
      if (rng() % 2) text[at] = byte;
      else text.insert(at, 1, byte);
    }
    try {
      const Manifest m = parse_manifest_text(text, "fuzz.yaml", "/b");
      ++parsed;
      for (const auto& module : m.modules) {
        nlohmann::json config;
        try {
          config = validate_config(module.config, schema, module.config_where, module.name);
        } catch (const ManifestError&) {
          continue;
        }
        EXPECT_NO_THROW((void)config.dump()) << "in:\n" << text;
      }
    } catch (const ManifestError& e) {
      ++rejected;
      for (const auto& d : e.diagnostics()) {
        EXPECT_GT(d.where.line, 0) << d.to_string() << "\nin:\n" << text;
        EXPECT_GT(d.where.column, 0) << d.to_string() << "\nin:\n" << text;
        not_utf8 += d.message.starts_with("invalid UTF-8 in the text ");
      }
    }
  }
  std::printf("any-byte mutations: %d parsed, %d rejected, %d diagnostics of text that is not UTF-8\n", parsed,
              rejected, not_utf8);
  EXPECT_GT(parsed, 40);
  EXPECT_GT(rejected, 1000);
  EXPECT_GT(not_utf8, 50) << "the mutations reach the encoding check";
}

}  // namespace
}  // namespace sfc::manifest
