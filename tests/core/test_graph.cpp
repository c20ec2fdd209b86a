// Brick::build checks a manifest against its plugins and reports every problem with its place.
#include <gtest/gtest.h>

#include "brick_fixture.hpp"
#include "sfc/core/brick.hpp"

namespace {

std::string build_errors(const std::filesystem::path& manifest) {
  try {
    sfc::core::Brick::build(sfc::manifest::parse_manifest_file(manifest));
  } catch (const sfc::manifest::ManifestError& e) {
    return e.what();
  }
  return "";
}

TEST(RuntimeGraph, RefusesAPluginOfTheWrongKind) {
  sfc::test::ScratchDir dir;
  auto m = dir.manifest("kind.yaml", R"(modules:
  - name: relay
    kind: sensor
    plugin: test-relay
)");
  auto msg = build_errors(m);
  EXPECT_NE(msg.find("kind.yaml:4:5: module 'relay' is declared kind sensor but plugin 'test-relay'"),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("is a fusion plugin"), std::string::npos) << msg;
}

TEST(RuntimeGraph, RefusesAPortTypeMismatchAtTheInput) {
  sfc::test::ScratchDir dir;
  auto m = dir.manifest("types.yaml", R"(modules:
  - name: src
    kind: sensor
    plugin: test-source
  - name: meshes
    kind: comms
    plugin: test-mesh-sink
    inputs:
      mesh: src.out
)");
  auto msg = build_errors(m);
  EXPECT_NE(msg.find("types.yaml:11:13: module 'meshes' input 'mesh' accepts mesh frames but 'src.out' produces "
                     "signal_1d frames"),
            std::string::npos) << msg;
}

TEST(RuntimeGraph, SuggestsTheNearestPortForAMisspeltOutputAndInput) {
  sfc::test::ScratchDir dir;
  auto m = dir.manifest("ports.yaml", R"(modules:
  - name: src
    kind: sensor
    plugin: test-source
  - name: sink
    kind: comms
    plugin: test-sink
    inputs:
      inn: src.out
      health: src.outt
    config: {report: r.json}
)");
  auto msg = build_errors(m);
  EXPECT_NE(msg.find("input 'inn' does not exist; did you mean 'in'?"), std::string::npos) << msg;
  EXPECT_NE(msg.find("output 'src.outt' does not exist; did you mean 'out'?"), std::string::npos) << msg;
}

TEST(RuntimeGraph, ValidatesConfigAgainstThePluginSchemaWithItsLocation) {
  sfc::test::ScratchDir dir;
  auto m = dir.manifest("config.yaml", R"(modules:
  - name: src
    kind: sensor
    plugin: test-source
    config:
      count: -5
      cuont: 3
)");
  auto msg = build_errors(m);
  EXPECT_NE(msg.find("config.yaml:8:14"), std::string::npos) << msg;
  EXPECT_NE(msg.find("count >= 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("config.yaml:9:7"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'count'?"), std::string::npos) << msg;
}

TEST(RuntimeGraph, ReportsAMissingPluginAtThePluginKey) {
  sfc::test::ScratchDir dir;
  auto m = dir.manifest("missing.yaml", R"(modules:
  - name: src
    kind: sensor
    plugin: test-sorce
)");
  auto msg = build_errors(m);
  EXPECT_NE(msg.find("missing.yaml:6:13: module 'src': no plugin 'test-sorce'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'test-source'?"), std::string::npos) << msg;
}

TEST(RuntimeGraph, AValidManifestBuildsWithoutRunningPluginCode) {
  sfc::test::ScratchDir dir;
  auto m = dir.manifest("ok.yaml", R"(modules:
  - name: src
    kind: sensor
    plugin: test-source
  - name: sink
    kind: comms
    plugin: test-sink
    inputs: {in: src.out, health: brick.health}
    config: {report: r.json}
)");
  auto brick = sfc::core::Brick::build(sfc::manifest::parse_manifest_file(m), false);
  ASSERT_EQ(brick->modules().size(), 2u);
  EXPECT_EQ(brick->modules()[0]->name(), "src");  // producers first
}

}  // namespace
