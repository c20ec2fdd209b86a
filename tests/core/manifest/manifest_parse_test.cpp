// A valid manifest turns into exactly the structures it describes.
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "diagnostics_matchers.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::manifest {
namespace {

const char* const full_manifest = R"(brick: demo-01
plugin_paths: [plugins, /opt/x, ../shared/lib/]
health_period: 0.5
supervision: { watchdog: 2.5, restart_initial: 0.2, restart_max: 30, max_restarts: 7 }
modules:
  - name: ticker
    kind: sensor
    plugin: ticker
    sha256: 0123456789ABCDEF0123456789abcdef0123456789abcdef0123456789ABCDEF
    config: { rate: 100, label: "x" }
  - name: stats
    kind: fusion
    plugin: ./lib/libstats.so
    inputs:
      samples: ticker.samples
      other: { from: ticker.samples, policy: drop-oldest, capacity: 8 }
  - name: uplink
    kind: comms
    plugin: /usr/lib/sfc/plugins/libdds.so
    inputs:
      report: { from: stats.summary }
      health: brick.health
)";

TEST(ManifestParse, FullManifestIntoEveryField) {
  const Manifest m = parse_manifest_text(full_manifest, "demo.yaml", "/bricks/demo");
  EXPECT_EQ(m.file, "demo.yaml");
  EXPECT_EQ(m.base_dir, "/bricks/demo");
  EXPECT_EQ(m.brick_id, "demo-01");
  ASSERT_EQ(m.plugin_paths.size(), 3u);
  EXPECT_EQ(m.plugin_paths[0], "/bricks/demo/plugins");
  EXPECT_EQ(m.plugin_paths[1], "/opt/x");
  EXPECT_EQ(m.plugin_paths[2], "/bricks/shared/lib");
  EXPECT_DOUBLE_EQ(m.health_period_s, 0.5);
  EXPECT_DOUBLE_EQ(m.supervision.watchdog_s, 2.5);
  EXPECT_DOUBLE_EQ(m.supervision.restart_initial_s, 0.2);
  EXPECT_DOUBLE_EQ(m.supervision.restart_max_s, 30.0);
  EXPECT_EQ(m.supervision.max_restarts, 7);
  ASSERT_EQ(m.modules.size(), 3u);

  const ModuleSpec& ticker = m.modules[0];
  EXPECT_EQ(ticker.name, "ticker");
  EXPECT_EQ(ticker.kind, ModuleKind::sensor);
  EXPECT_EQ(ticker.plugin, "ticker");
  ASSERT_TRUE(ticker.sha256.has_value());
  EXPECT_EQ(*ticker.sha256, "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef");
  EXPECT_TRUE(ticker.inputs.empty());
  ASSERT_TRUE(ticker.config.IsMap());
  EXPECT_EQ(ticker.config["rate"].Scalar(), "100");
  EXPECT_EQ(ticker.config["label"].Scalar(), "x");
  EXPECT_EQ(ticker.where.line, 6);
  EXPECT_EQ(ticker.where.column, 5);
  EXPECT_EQ(ticker.plugin_where.line, 8);
  EXPECT_EQ(ticker.plugin_where.column, 13);
  EXPECT_EQ(ticker.config_where.line, 10);
  EXPECT_EQ(ticker.config_where.column, 13);
  EXPECT_EQ(ticker.where.file, "demo.yaml");

  const ModuleSpec& stats = m.modules[1];
  EXPECT_EQ(stats.name, "stats");
  EXPECT_EQ(stats.kind, ModuleKind::fusion);
  EXPECT_EQ(stats.plugin, "/bricks/demo/lib/libstats.so");
  EXPECT_FALSE(stats.sha256.has_value());
  EXPECT_TRUE(stats.config.IsNull());
  EXPECT_EQ(stats.config_where.line, stats.where.line);  // no config block: the module itself
  ASSERT_EQ(stats.inputs.size(), 2u);
  const InputSpec& samples = stats.inputs[0];
  EXPECT_EQ(samples.port, "samples");
  EXPECT_EQ(samples.from.module, "ticker");
  EXPECT_EQ(samples.from.port, "samples");
  EXPECT_EQ(samples.policy, QueuePolicy::block);
  EXPECT_EQ(samples.capacity, 64u);
  EXPECT_EQ(samples.where.line, 15);
  EXPECT_EQ(samples.where.column, 7);
  EXPECT_EQ(samples.from.where.line, 15);
  EXPECT_EQ(samples.from.where.column, 16);
  const InputSpec& other = stats.inputs[1];
  EXPECT_EQ(other.port, "other");
  EXPECT_EQ(other.from.module, "ticker");
  EXPECT_EQ(other.from.port, "samples");
  EXPECT_EQ(other.policy, QueuePolicy::drop_oldest);
  EXPECT_EQ(other.capacity, 8u);
  EXPECT_EQ(other.from.where.line, 16);
  EXPECT_EQ(other.from.where.column, 22);

  const ModuleSpec& uplink = m.modules[2];
  EXPECT_EQ(uplink.kind, ModuleKind::comms);
  EXPECT_EQ(uplink.plugin, "/usr/lib/sfc/plugins/libdds.so");
  ASSERT_EQ(uplink.inputs.size(), 2u);
  EXPECT_EQ(uplink.inputs[0].from.module, "stats");
  EXPECT_EQ(uplink.inputs[0].from.port, "summary");
  EXPECT_EQ(uplink.inputs[0].policy, QueuePolicy::block);
  EXPECT_EQ(uplink.inputs[0].capacity, 64u);
  EXPECT_EQ(uplink.inputs[1].from.module, "brick");
  EXPECT_EQ(uplink.inputs[1].from.port, "health");

  EXPECT_EQ(m.find("stats"), &m.modules[1]);
  EXPECT_EQ(m.find("nope"), nullptr);
}

TEST(ManifestParse, DefaultsWhenOptionalKeysAreAbsent) {
  const Manifest m = parse_manifest_text("brick: b\nmodules:\n  - {name: a, kind: sensor, plugin: p}\n", "m.yaml", "/d");
  EXPECT_TRUE(m.plugin_paths.empty());
  EXPECT_DOUBLE_EQ(m.health_period_s, 1.0);
  EXPECT_DOUBLE_EQ(m.supervision.watchdog_s, 5.0);
  EXPECT_DOUBLE_EQ(m.supervision.restart_initial_s, 0.1);
  EXPECT_DOUBLE_EQ(m.supervision.restart_max_s, 10.0);
  EXPECT_EQ(m.supervision.max_restarts, 0);
  ASSERT_EQ(m.modules.size(), 1u);
  EXPECT_TRUE(m.modules[0].inputs.empty());
  EXPECT_TRUE(m.modules[0].config.IsNull());
}

TEST(ManifestParse, HealthPeriodZeroTurnsHealthOff) {
  const Manifest m =
      parse_manifest_text("brick: b\nhealth_period: 0\nmodules:\n  - {name: a, kind: sensor, plugin: p}\n", "m.yaml", "/d");
  EXPECT_EQ(m.health_period_s, 0.0);
}

TEST(ManifestParse, EnumNamesRoundTrip) {
  EXPECT_EQ(to_string(ModuleKind::sensor), "sensor");
  EXPECT_EQ(to_string(ModuleKind::fusion), "fusion");
  EXPECT_EQ(to_string(ModuleKind::comms), "comms");
  EXPECT_EQ(to_string(QueuePolicy::block), "block");
  EXPECT_EQ(to_string(QueuePolicy::drop_oldest), "drop-oldest");
  EXPECT_EQ(module_kind_from_string("fusion"), ModuleKind::fusion);
  EXPECT_EQ(module_kind_from_string("Fusion"), std::nullopt);
  EXPECT_EQ(queue_policy_from_string("drop-oldest"), QueuePolicy::drop_oldest);
  EXPECT_EQ(queue_policy_from_string("drop_oldest"), std::nullopt);
}

TEST(ManifestParse, FileResolvesPathsAgainstItsDirectory) {
  const auto dir = std::filesystem::temp_directory_path() / ("sfc_manifest_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "conf");
  const auto file = dir / "conf" / "brick.yaml";
  {
    std::ofstream out(file);
    out << "brick: on-disk\nplugin_paths: [../plugins]\nmodules:\n  - {name: a, kind: sensor, plugin: bin/a.so}\n";
  }
  const Manifest m = parse_manifest_file(file);
  EXPECT_EQ(m.file, file);
  EXPECT_EQ(m.base_dir, dir / "conf");
  EXPECT_EQ(m.brick_id, "on-disk");
  ASSERT_EQ(m.plugin_paths.size(), 1u);
  EXPECT_EQ(m.plugin_paths[0], dir / "plugins");
  EXPECT_EQ(m.modules[0].plugin, (dir / "conf" / "bin" / "a.so").string());
  EXPECT_EQ(m.modules[0].where.file, file.string());

  const auto diagnostics = testing::diagnostics_of([&] { parse_manifest_file(dir / "missing.yaml"); });
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].to_string(), (dir / "missing.yaml").string() +
                                            ": cannot read the manifest: No such file or directory");
  const auto directory = testing::diagnostics_of([&] { parse_manifest_file(dir); });
  ASSERT_EQ(directory.size(), 1u);
  EXPECT_NE(directory[0].message.find("is a directory"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ManifestParse, DiagnosticFormatting) {
  EXPECT_EQ((Diagnostic{{"a.yaml", 3, 7}, "bad"}).to_string(), "a.yaml:3:7: bad");
  EXPECT_EQ((Diagnostic{{"a.yaml", 3, 0}, "bad"}).to_string(), "a.yaml:3: bad");
  EXPECT_EQ((Diagnostic{{"a.yaml", 0, 0}, "bad"}).to_string(), "a.yaml: bad");
  EXPECT_EQ((Diagnostic{{"", 0, 0}, "bad"}).to_string(), "bad");
  const ManifestError error({{{"a.yaml", 1, 2}, "one"}, {{"a.yaml", 3, 4}, "two"}});
  EXPECT_STREQ(error.what(), "a.yaml:1:2: one\na.yaml:3:4: two");
  EXPECT_EQ(error.diagnostics().size(), 2u);
}

}  // namespace
}  // namespace sfc::manifest
