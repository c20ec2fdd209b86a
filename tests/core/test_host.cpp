// The sfc-brick process under POSIX signals: SIGTERM drains and exits 0, SIGHUP reloads, a
// broken reload leaves the running brick alone, and the CLI's exit codes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "brick_fixture.hpp"
#include "host_process.hpp"
#include "sfc/plugin.h"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

using sfc::test::HostProcess;

std::string pipeline(const sfc::test::ScratchDir& dir, const std::string& report, int sink_delay_us = 0) {
  return "modules:\n  - name: src\n    kind: sensor\n    plugin: test-source\n    config: {interval_us: 200}\n"
         "  - name: sink\n    kind: comms\n    plugin: test-sink\n    inputs:\n      in: {from: src.out, capacity: 4096}\n"
         "    config: {report: " + (dir / report).string() + ", delay_us: " + std::to_string(sink_delay_us) + "}\n";
}

uint64_t summary_count(const std::string& log, const std::string& module, const std::string& field) {
  std::regex re("module summary\" module=" + module + " .*" + field + "=([0-9]+)");
  std::smatch m;
  uint64_t last = 0;
  for (auto it = log.cbegin(); std::regex_search(it, log.cend(), m, re); it = m.suffix().first) last = std::stoull(m[1]);
  return last;
}

TEST(RuntimeHost, SigtermMidStreamDrainsEveryQueuedFrameAndExitsZero) {
  sfc::test::ScratchDir dir;
  auto manifest = dir.manifest("brick.yaml", pipeline(dir, "sink.json", 500));
  HostProcess host({"run", manifest.string()}, dir / "host.log");
  ASSERT_TRUE(host.wait_for_log("brick running")) << host.log();
  std::this_thread::sleep_for(500ms);  // the sink is slower than the source: its queue fills
  host.signal(SIGTERM);
  ASSERT_EQ(host.wait(), 0) << host.log();
  auto report = sfc::test::read_report(dir / "sink.json");
  ASSERT_TRUE(report.is_object()) << host.log();
  uint64_t emitted = summary_count(host.log(), "src", "out");
  EXPECT_GT(emitted, 100u) << host.log();
  EXPECT_EQ(report["frames"], emitted) << "every emitted frame was processed before exit";
  EXPECT_EQ(summary_count(host.log(), "sink", "drops"), 0u);
}

TEST(RuntimeHost, SighupReloadsAChangedManifest) {
  sfc::test::ScratchDir dir;
  auto manifest = dir.manifest("brick.yaml", pipeline(dir, "first.json"));
  HostProcess host({"run", manifest.string()}, dir / "host.log");
  ASSERT_TRUE(host.wait_for_log("brick running")) << host.log();
  std::this_thread::sleep_for(200ms);
  dir.manifest("brick.yaml", pipeline(dir, "second.json"), "brick: reloaded-brick\n");
  host.signal(SIGHUP);
  ASSERT_TRUE(host.wait_for_log("reload complete")) << host.log();
  std::this_thread::sleep_for(200ms);
  host.signal(SIGTERM);
  ASSERT_EQ(host.wait(), 0) << host.log();
  auto first = sfc::test::read_report(dir / "first.json");
  auto second = sfc::test::read_report(dir / "second.json");
  ASSERT_TRUE(first.is_object() && second.is_object()) << host.log();
  EXPECT_GT(first["frames"], 0);
  EXPECT_GT(second["frames"], 0);
  EXPECT_NE(host.log().find("brick=reloaded-brick"), std::string::npos) << host.log();
}

TEST(RuntimeHost, ABrokenReloadLeavesTheRunningBrickAlone) {
  sfc::test::ScratchDir dir;
  auto manifest = dir.manifest("brick.yaml", pipeline(dir, "sink.json"));
  HostProcess host({"run", manifest.string()}, dir / "host.log");
  ASSERT_TRUE(host.wait_for_log("brick running")) << host.log();
  std::ofstream(manifest) << "brick: test-brick\nmodules:\n  - name: src\n    kind: sensor\n    plugn: test-source\n";
  host.signal(SIGHUP);
  ASSERT_TRUE(host.wait_for_log("reload refused, the running brick continues")) << host.log();
  EXPECT_NE(host.log().find("did you mean 'plugin'?"), std::string::npos) << host.log();
  std::this_thread::sleep_for(300ms);
  host.signal(SIGTERM);
  ASSERT_EQ(host.wait(), 0) << host.log();
  auto report = sfc::test::read_report(dir / "sink.json");
  ASSERT_TRUE(report.is_object()) << host.log();
  EXPECT_EQ(report["frames"], summary_count(host.log(), "src", "out")) << "one brick ran throughout, nothing lost";
  EXPECT_EQ(host.log().find("reload complete"), std::string::npos);
}

// A byte that is not UTF-8 in a config string of the reloaded manifest (here the sink's report path)
// used to pass the reader and abort the host (exit 134) when the config was serialized for the plugin.
TEST(RuntimeHost, AReloadWithTextThatIsNotUtf8IsRefusedAndTheBrickRunsOn) {
  sfc::test::ScratchDir dir;
  auto manifest = dir.manifest("brick.yaml", pipeline(dir, "first.json"));
  HostProcess host({"run", manifest.string()}, dir / "host.log");
  ASSERT_TRUE(host.wait_for_log("brick running")) << host.log();
  std::this_thread::sleep_for(200ms);
  dir.manifest("brick.yaml", pipeline(dir, "bad\xFFname.json"));
  host.signal(SIGHUP);
  ASSERT_TRUE(host.wait_for_log("reload refused, the running brick continues")) << host.log();
  EXPECT_TRUE(std::regex_search(host.log(), std::regex("brick\\.yaml:13:22: invalid UTF-8 in the text '.*/bad\\.\\.\\.': "
                                                       "its byte [0-9]+ is 0xFF, which does not begin a valid UTF-8 sequence")))
      << host.log();
  // Still running: the next reload, of a good manifest, is taken.
  std::this_thread::sleep_for(200ms);
  dir.manifest("brick.yaml", pipeline(dir, "second.json"));
  host.signal(SIGHUP);
  ASSERT_TRUE(host.wait_for_log("reload complete")) << host.log();
  std::this_thread::sleep_for(200ms);
  host.signal(SIGTERM);
  ASSERT_EQ(host.wait(), 0) << host.log();
  auto first = sfc::test::read_report(dir / "first.json");
  auto second = sfc::test::read_report(dir / "second.json");
  ASSERT_TRUE(first.is_object() && second.is_object()) << host.log();
  EXPECT_GT(first["frames"], 0);
  EXPECT_GT(second["frames"], 0);
  EXPECT_FALSE(fs::exists(dir / "bad\xFFname.json"));
}

TEST(RuntimeHost, AReloadWhoseModuleFailsToStartRollsBack) {
  sfc::test::ScratchDir dir;
  auto manifest = dir.manifest("brick.yaml", pipeline(dir, "first.json"));
  HostProcess host({"run", manifest.string()}, dir / "host.log");
  ASSERT_TRUE(host.wait_for_log("brick running")) << host.log();
  std::string failing = pipeline(dir, "second.json");
  failing.replace(failing.find("{interval_us: 200}"), 18, "{fail_start: true}");
  dir.manifest("brick.yaml", failing);
  host.signal(SIGHUP);
  ASSERT_TRUE(host.wait_for_log("rolled back to the previous manifest")) << host.log();
  EXPECT_NE(host.log().find("module 'src' failed to start: source configured to fail on start"), std::string::npos);
  std::this_thread::sleep_for(200ms);
  host.signal(SIGTERM);
  ASSERT_EQ(host.wait(), 0) << host.log();
  auto first = sfc::test::read_report(dir / "first.json");
  ASSERT_TRUE(first.is_object()) << host.log();
  EXPECT_GT(first["frames"], 0) << "the previous manifest runs again after the rollback";
}

TEST(RuntimeHost, ValidateReturnsThreeWithTheErrorsAndZeroWhenValid) {
  sfc::test::ScratchDir dir;
  auto good = dir.manifest("good.yaml", pipeline(dir, "x.json"));
  auto bad = dir.manifest("bad.yaml", "modules:\n  - name: src\n    kind: sensro\n    plugin: test-source\n");
  HostProcess ok({"validate", good.string()}, dir / "ok.log");
  EXPECT_EQ(ok.wait(), 0) << ok.log();
  EXPECT_NE(ok.log().find("valid (brick 'test-brick', 2 modules)"), std::string::npos) << ok.log();
  HostProcess ko({"validate", bad.string()}, dir / "ko.log");
  EXPECT_EQ(ko.wait(), 3) << ko.log();
  EXPECT_NE(ko.log().find("bad.yaml:5:11"), std::string::npos) << ko.log();
  EXPECT_FALSE(fs::exists(dir / "x.json")) << "validate ran no plugin code";
}

TEST(RuntimeHost, UsageErrorsExitTwoAndHelpExitsZero) {
  sfc::test::ScratchDir dir;
  HostProcess bad({"run", "--for", "-3"}, dir / "bad.log");
  EXPECT_EQ(bad.wait(), 2) << bad.log();
  HostProcess help({"--help"}, dir / "help.log");
  EXPECT_EQ(help.wait(), 0);
  EXPECT_NE(help.log().find("validate"), std::string::npos) << help.log();
  HostProcess version({"--version"}, dir / "version.log");
  EXPECT_EQ(version.wait(), 0);
  EXPECT_NE(version.log().find("plugin ABI " + std::to_string(SFC_ABI_MAJOR) + "." + std::to_string(SFC_ABI_MINOR)), std::string::npos) << version.log();
}

TEST(RuntimeHost, PluginsListsDescriptorsAsJsonWithoutStartingThem) {
  sfc::test::ScratchDir dir;
  HostProcess list({"plugins", "--json", "--path", SFC_TEST_PLUGIN_DIR}, dir / "list.log");
  EXPECT_EQ(list.wait(), 3) << "the deliberately broken test plugins are reported";
  auto log = list.log();
  auto start = log.find("[\n");
  ASSERT_NE(start, std::string::npos) << log;
  auto json = nlohmann::json::parse(log.substr(start, log.rfind(']') - start + 1));
  std::set<std::string> names;
  for (const auto& p : json) names.insert(p["name"].get<std::string>());
  EXPECT_TRUE(names.count("test-source") && names.count("test-sink") && names.count("ticker")) << log;
  EXPECT_NE(log.find("built for plugin ABI 2.0"), std::string::npos);
}

}  // namespace
