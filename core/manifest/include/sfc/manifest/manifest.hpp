// The brick manifest: which plugins a brick runs, how their ports are wired and how they are configured.
//
// A manifest is a YAML file (reference: docs/manifest.md). The reader checks everything it can know
// without loading a plugin: keys, types, names, references between modules, queue policies, dependency
// cycles. It collects every problem it finds and throws them together as one ManifestError, each
// naming file:line:column, what was found and what is valid. Module configs stay YAML here; once the
// host has read a plugin's schema it validates the block with validate_config() (config_schema.hpp),
// which still knows the lines and columns.
//
//   sfc::manifest::Manifest m = sfc::manifest::parse_manifest_file("configs/demo.yaml");
//   for (const auto& module : m.modules)
//     for (const auto& input : module.inputs)
//       std::cout << input.from.module << '.' << input.from.port << " -> "
//                 << module.name << '.' << input.port << '\n';
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sfc/manifest/diagnostic.hpp"

namespace sfc::manifest {

enum class ModuleKind { sensor, fusion, comms };
std::string_view to_string(ModuleKind kind);  // "sensor", "fusion", "comms"
std::optional<ModuleKind> module_kind_from_string(std::string_view text);

// What a full input queue does with a new frame: make the producer wait, or drop the oldest queued
// frame (and count the drop).
enum class QueuePolicy { block, drop_oldest };
std::string_view to_string(QueuePolicy policy);  // "block", "drop-oldest" (as written in a manifest)
std::optional<QueuePolicy> queue_policy_from_string(std::string_view text);

// The module the host itself appears as: its output port `health` carries the health frames.
inline constexpr std::string_view host_module_name = "brick";
inline constexpr std::string_view host_health_port = "health";

// "module.port", the output port an input reads from.
struct PortRef {
  std::string module, port;
  Location where;  // the reference's text in the manifest
};

struct InputSpec {
  std::string port;  // the consuming module's input port
  PortRef from;
  QueuePolicy policy = QueuePolicy::block;
  std::size_t capacity = 64;  // frames, 1..max_queue_capacity
  Location where;             // the input's key
};

inline constexpr std::size_t max_queue_capacity = 1048576;

struct ModuleSpec {
  std::string name;
  ModuleKind kind = ModuleKind::sensor;
  // A plugin name, looked up in the plugin paths by the host, or, if it contains '/', a path to the
  // shared library; a relative path is resolved against the manifest's directory.
  std::string plugin;
  std::optional<std::string> sha256;  // 64 hex digits, lower-cased
  std::vector<InputSpec> inputs;      // in manifest order
  YAML::Node config;                  // null node if absent; validated later against the plugin's schema
  Location where;                     // the module's entry in `modules`
  Location plugin_where;              // the `plugin` value
  Location config_where;              // the `config` value, or the module's entry if it has none
};

struct Supervision {
  double watchdog_s = 5.0;         // a module busy in one call longer than this has failed; > 0
  double restart_initial_s = 0.1;  // first restart delay, doubled after each failure; > 0
  double restart_max_s = 10.0;     // ceiling of the restart delay; >= restart_initial_s
  int max_restarts = 0;            // 0 = unlimited
};

struct Manifest {
  std::filesystem::path file;
  std::filesystem::path base_dir;  // what relative paths resolve against: the file's directory
  std::string brick_id;
  std::vector<std::filesystem::path> plugin_paths;  // resolved relative to the manifest's directory
  double health_period_s = 1.0;                     // 0 = off
  Supervision supervision;
  std::vector<ModuleSpec> modules;  // in manifest order

  const ModuleSpec* find(std::string_view name) const;
};

// Reads and checks a manifest file. Relative paths in it are resolved against the file's directory
// (made absolute). Throws ManifestError with every problem found, including an unreadable file.
Manifest parse_manifest_file(const std::filesystem::path& file);

// The same for text in memory: `file_name` names it in diagnostics and in Manifest::file, `base_dir`
// is what relative paths are resolved against.
Manifest parse_manifest_text(std::string_view yaml, std::string file_name, std::filesystem::path base_dir);

}  // namespace sfc::manifest
