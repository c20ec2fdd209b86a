#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "dependency_cycles.hpp"
#include "sfc/manifest/manifest.hpp"
#include "sfc/manifest/suggest.hpp"
#include "yaml_text.hpp"

namespace sfc::manifest {

std::string_view to_string(ModuleKind kind) {
  switch (kind) {
    case ModuleKind::sensor: return "sensor";
    case ModuleKind::fusion: return "fusion";
    case ModuleKind::comms: return "comms";
  }
  return "?";
}

std::optional<ModuleKind> module_kind_from_string(std::string_view text) {
  for (ModuleKind kind : {ModuleKind::sensor, ModuleKind::fusion, ModuleKind::comms})
    if (text == to_string(kind)) return kind;
  return std::nullopt;
}

std::string_view to_string(QueuePolicy policy) {
  switch (policy) {
    case QueuePolicy::block: return "block";
    case QueuePolicy::drop_oldest: return "drop-oldest";
  }
  return "?";
}

std::optional<QueuePolicy> queue_policy_from_string(std::string_view text) {
  for (QueuePolicy policy : {QueuePolicy::block, QueuePolicy::drop_oldest})
    if (text == to_string(policy)) return policy;
  return std::nullopt;
}

const ModuleSpec* Manifest::find(std::string_view name) const {
  for (const auto& module : modules)
    if (module.name == name) return &module;
  return nullptr;
}

namespace {

using detail::describe;
using detail::format_number;
using detail::join;
using detail::MapEntry;
using detail::quote;

const std::vector<std::string> top_keys = {"brick", "plugin_paths", "health_period", "supervision", "modules"};
const std::vector<std::string> supervision_keys = {"watchdog", "restart_initial", "restart_max", "max_restarts"};
const std::vector<std::string> module_keys = {"name", "kind", "plugin", "sha256", "inputs", "config"};
const std::vector<std::string> input_keys = {"from", "policy", "capacity"};
const std::vector<std::string> kind_names = {"sensor", "fusion", "comms"};
const std::vector<std::string> policy_names = {"block", "drop-oldest"};

const std::regex brick_id_pattern("[A-Za-z0-9_.-]{1,63}");
const std::regex module_name_pattern("[a-z][a-z0-9_-]*");
const std::regex port_name_pattern("[A-Za-z_][A-Za-z0-9_-]*");

const MapEntry* find_entry(const std::vector<MapEntry>& entries, std::string_view key) {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

class ManifestReader {
 public:
  ManifestReader(std::string file, std::filesystem::path base_dir)
      : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  Manifest read(std::string_view text) {
    Manifest manifest;
    manifest.file = file_;
    manifest.base_dir = base_dir_;
    YAML::Node document;
    try {
      check_single_document(text);
      if (!diagnostics_.empty()) throw ManifestError(std::move(diagnostics_));
      document = YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      error({file_, e.mark.line + 1, e.mark.column + 1}, "YAML syntax error: " + e.msg);
      throw ManifestError(std::move(diagnostics_));
    }
    if (document.IsNull()) {
      error({file_, 1, 1}, "the manifest is empty; expected a map with keys " + join(top_keys) +
                               " (brick and modules are required)");
    } else if (!document.IsMap()) {
      error(where(document), "a manifest must be a map with keys " + join(top_keys) + "; found " + describe(document));
    } else {
      read_top(document, manifest);
    }
    if (!diagnostics_.empty()) {
      detail::sort_by_place(diagnostics_);
      throw ManifestError(std::move(diagnostics_));
    }
    return manifest;
  }

 private:
  // A manifest is one YAML document; YAML::Load would silently drop the others. Walks the document
  // events instead of YAML::LoadAll because yaml-cpp 0.7 does not consume a stray ',' at the start
  // of a document: LoadAll then returns empty documents forever until memory runs out.
  void check_single_document(std::string_view text) {
    struct DocumentStarts : YAML::EventHandler {
      std::vector<YAML::Mark> starts;
      void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
      void OnDocumentEnd() override {}
      void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
      void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
      // yaml-cpp passes the bytes of a UTF-8 file through unchecked, so text that is not UTF-8 would
      // reach a plugin's config, which is JSON and cannot hold it. Keys and values are checked here,
      // on the parser's events: aliases are not expanded, and comments (which reach no one) are not
      // judged.
      std::vector<std::pair<YAML::Mark, std::string>> bad_text;
      void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
        if (starts.size() != 1) return;
        if (const auto bad = detail::invalid_utf8_offset(value)) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(value[*bad]));
          bad_text.emplace_back(mark, "invalid UTF-8 in the text " + quote(value.substr(0, *bad) + "...") + ": its byte " +
                                          std::to_string(*bad + 1) + " is " + hex +
                                          ", which does not begin a valid UTF-8 sequence; a manifest's text must be "
                                          "UTF-8 (save the file as UTF-8; non-ASCII characters are fine encoded so)");
        }
      }
      void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
      void OnSequenceEnd() override {}
      void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
      void OnMapEnd() override {}
    } handler;
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    const auto report_bad_text = [&] {
      for (const auto& [mark, message] : handler.bad_text) error({file_, mark.line + 1, mark.column + 1}, message);
    };
    while (parser.HandleNextDocument(handler)) {
      const auto& starts = handler.starts;
      if (starts.size() >= 2 && starts[starts.size() - 1].pos == starts[starts.size() - 2].pos) {
        const YAML::Mark& stuck = starts.back();
        const std::size_t pos = static_cast<std::size_t>(stuck.pos);
        const std::string found = pos < text.size() ? quote(std::string(1, text[pos])) : "the end of the file";
        error({file_, stuck.line + 1, stuck.column + 1}, "YAML syntax error: unexpected " + found);
        report_bad_text();
        return;
      }
      if (starts.size() >= 2) {
        const YAML::Mark& second = starts[1];
        error({file_, second.line + 1, second.column + 1},
              "a manifest is a single YAML document, but a second one starts here (remove the '---' separator)");
        report_bad_text();
        return;
      }
    }
    report_bad_text();
  }

  void error(Location where, std::string message) { diagnostics_.push_back({std::move(where), std::move(message)}); }
  Location where(const YAML::Node& node, const Location& fallback = {}) const {
    return detail::location_of(node, file_, fallback);
  }

  std::filesystem::path resolve(const std::string& path) const {
    std::filesystem::path p = (base_dir_ / path).lexically_normal();
    if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();  // "plugins/" names "plugins"
    return p;
  }

  void read_top(const YAML::Node& root, Manifest& manifest) {
    const Location root_where = where(root, {file_, 1, 1});
    const auto entries = detail::read_map(root, file_, "at the top level", top_keys, diagnostics_);

    if (const MapEntry* e = find_entry(entries, "brick")) {
      read_brick_id(*e, manifest);
    } else {
      error(root_where, "missing required key 'brick' at the top level (the brick id: 1 to 63 characters "
                        "from A-Z a-z 0-9 _ . -)");
    }
    if (const MapEntry* e = find_entry(entries, "plugin_paths")) read_plugin_paths(*e, manifest);
    if (const MapEntry* e = find_entry(entries, "health_period")) {
      if (auto seconds = read_seconds(*e, "health_period", "health_period", ">=", 0.0,
                                      " (seconds; 0 turns health frames off)"))
        manifest.health_period_s = *seconds;
    }
    if (const MapEntry* e = find_entry(entries, "supervision")) read_supervision(*e, manifest.supervision);
    if (const MapEntry* e = find_entry(entries, "modules")) {
      read_modules(*e, manifest);
    } else {
      error(root_where, "missing required key 'modules' at the top level (a non-empty list of modules, "
                        "each with keys " + join(module_keys) + ")");
    }
  }

  void read_brick_id(const MapEntry& e, Manifest& manifest) {
    const std::string valid = "the brick id: 1 to 63 characters from A-Z a-z 0-9 _ . -";
    if (!e.value.IsScalar()) {
      error(e.value_where, "'brick' must be " + valid + "; found " + describe(e.value));
      return;
    }
    if (!std::regex_match(e.value.Scalar(), brick_id_pattern)) {
      error(e.value_where, "brick id " + quote(e.value.Scalar()) + " is invalid; expected " + valid);
      return;
    }
    manifest.brick_id = e.value.Scalar();
  }

  void read_plugin_paths(const MapEntry& e, Manifest& manifest) {
    if (!e.value.IsSequence()) {
      error(e.value_where, "'plugin_paths' must be a list of directories (e.g. [plugins, /opt/sfc/plugins]); "
                           "found " + describe(e.value));
      return;
    }
    for (const YAML::Node& item : e.value) {
      if (!item.IsScalar()) {
        error(where(item, e.value_where), "each entry of 'plugin_paths' must be a directory, found " + describe(item));
      } else if (item.Scalar().empty()) {
        error(where(item, e.value_where), "an entry of 'plugin_paths' is empty; expected a directory");
      } else {
        manifest.plugin_paths.push_back(resolve(item.Scalar()));
      }
    }
  }

  // A number of seconds that must satisfy `name op bound`; reports and returns nullopt otherwise.
  std::optional<double> read_seconds(const MapEntry& e, const std::string& key, const std::string& name,
                                     const std::string& op, double bound, const std::string& note) {
    const auto value = detail::to_number(e.value);
    if (!value) {
      error(e.value_where, quote(key) + " must be a number of seconds, found " + describe(e.value));
      return std::nullopt;
    }
    const bool ok = op == ">=" ? *value >= bound : *value > bound;
    if (!ok) {
      error(e.value_where, name + " = " + e.value.Scalar() + ". Violated constraint: " + name + " " + op + " " +
                               format_number(bound) + note);
      return std::nullopt;
    }
    return value;
  }

  void read_supervision(const MapEntry& e, Supervision& supervision) {
    if (!e.value.IsMap()) {
      error(e.value_where, "'supervision' must be a map with optional keys " + join(supervision_keys) +
                               "; found " + describe(e.value));
      return;
    }
    const auto entries = detail::read_map(e.value, file_, "in 'supervision'", supervision_keys, diagnostics_);
    if (const MapEntry* w = find_entry(entries, "watchdog")) {
      if (auto s = read_seconds(*w, "watchdog", "supervision.watchdog", ">", 0.0, " (seconds)")) supervision.watchdog_s = *s;
    }
    if (const MapEntry* r = find_entry(entries, "restart_initial")) {
      if (auto s = read_seconds(*r, "restart_initial", "supervision.restart_initial", ">", 0.0, " (seconds)"))
        supervision.restart_initial_s = *s;
    }
    if (const MapEntry* r = find_entry(entries, "restart_max")) {
      if (auto s = read_seconds(*r, "restart_max", "supervision.restart_max", ">", 0.0, " (seconds)")) {
        supervision.restart_max_s = *s;
        if (*s < supervision.restart_initial_s)
          error(r->value_where, "supervision.restart_max = " + r->value.Scalar() +
                                    ". Violated constraint: supervision.restart_max >= supervision.restart_initial (" +
                                    format_number(supervision.restart_initial_s) + ")");
      }
    }
    if (const MapEntry* m = find_entry(entries, "max_restarts")) {
      const auto count = detail::to_integer(m->value);
      if (!count) {
        error(m->value_where, "'max_restarts' must be a whole number of restarts (0 = unlimited), found " +
                                  describe(m->value));
      } else if (*count < 0 || *count > INT32_MAX) {
        error(m->value_where, "supervision.max_restarts = " + m->value.Scalar() +
                                  ". Violated constraint: 0 <= supervision.max_restarts <= 2147483647 (0 = unlimited)");
      } else {
        supervision.max_restarts = static_cast<int>(*count);
      }
    }
  }

  void read_modules(const MapEntry& e, Manifest& manifest) {
    if (!e.value.IsSequence() || e.value.size() == 0) {
      error(e.value_where, "'modules' must be a non-empty list of modules, each a map with keys " +
                               join(module_keys) + "; found " +
                               (e.value.IsSequence() ? std::string("an empty list") : describe(e.value)));
      return;
    }
    std::size_t index = 0;
    for (const YAML::Node& item : e.value) {
      ++index;
      if (!item.IsMap()) {
        error(where(item, e.value_where), "module #" + std::to_string(index) + " must be a map with keys " +
                                              join(module_keys) + "; found " + describe(item));
        continue;
      }
      ModuleSpec module;
      if (read_module(item, index, module)) manifest.modules.push_back(std::move(module));
    }
    check_references(manifest.modules);
    for (auto& d : detail::find_dependency_cycles(manifest.modules)) diagnostics_.push_back(std::move(d));
  }

  // False when the module cannot take part in further checks (it has no usable name).
  bool read_module(const YAML::Node& node, std::size_t index, ModuleSpec& module) {
    module.where = where(node);
    module.config_where = module.where;
    std::string label = "module #" + std::to_string(index);
    // The name first, so every later message can say which module it is about.
    for (auto it = node.begin(); it != node.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == "name" && it->second.IsScalar()) {
        label = "module " + quote(it->second.Scalar());
        break;
      }
    const auto entries = detail::read_map(node, file_, "in " + label, module_keys, diagnostics_);

    bool named = false;
    if (const MapEntry* e = find_entry(entries, "name")) {
      named = read_module_name(*e, module);
    } else {
      error(module.where, label + " is missing required key 'name'");
    }

    if (const MapEntry* e = find_entry(entries, "kind")) {
      read_kind(*e, label, module);
    } else {
      error(module.where, label + " is missing required key 'kind' (one of " + join(kind_names) + ")");
    }

    if (const MapEntry* e = find_entry(entries, "plugin")) {
      module.plugin_where = e->value_where;
      if (!e->value.IsScalar() || e->value.Scalar().empty()) {
        error(e->value_where, label + " key 'plugin' must be a plugin name or a path to a plugin library; found " +
                                  describe(e->value));
      } else if (e->value.Scalar().find('/') != std::string::npos) {
        module.plugin = resolve(e->value.Scalar()).string();
      } else {
        module.plugin = e->value.Scalar();
      }
    } else {
      error(module.where, label + " is missing required key 'plugin' (a plugin name or a path to a plugin library)");
    }

    if (const MapEntry* e = find_entry(entries, "sha256")) read_sha256(*e, label, module);
    if (const MapEntry* e = find_entry(entries, "inputs")) read_inputs(*e, label, module);
    if (const MapEntry* e = find_entry(entries, "config")) {
      module.config_where = e->value_where;
      if (e->value.IsMap() || e->value.IsNull()) {
        module.config = e->value;
      } else {
        error(e->value_where, label + " key 'config' must be a map of settings for the plugin; found " +
                                  describe(e->value));
      }
    }
    return named;
  }

  bool read_module_name(const MapEntry& e, ModuleSpec& module) {
    if (!e.value.IsScalar()) {
      error(e.value_where, "a module name must be a lower-case letter followed by lower-case letters, digits, "
                           "'_' or '-'; found " + describe(e.value));
      return false;
    }
    const std::string& name = e.value.Scalar();
    module.name = name;
    if (name == host_module_name) {
      error(e.value_where, "module name 'brick' is reserved for the host (its output 'brick.health' carries "
                           "the health frames); choose another name");
    } else if (!std::regex_match(name, module_name_pattern)) {
      error(e.value_where, "module name " + quote(name) + " is invalid; expected a lower-case letter followed "
                           "by lower-case letters, digits, '_' or '-'");
    }
    const auto first = std::find_if(names_.begin(), names_.end(), [&](const auto& n) { return n.first == name; });
    if (first != names_.end()) {
      error(e.value_where, "duplicate module name " + quote(name) + " (first defined at " +
                               detail::line_column(first->second) + "); module names must be unique");
      return false;
    }
    names_.emplace_back(name, e.value_where);
    return true;
  }

  void read_kind(const MapEntry& e, const std::string& label, ModuleSpec& module) {
    if (e.value.IsScalar()) {
      if (auto kind = module_kind_from_string(e.value.Scalar())) {
        module.kind = *kind;
        return;
      }
      std::string message = label + " has unknown kind " + quote(e.value.Scalar());
      const auto guess = nearest(e.value.Scalar(), kind_names);
      message += guess ? "; did you mean " + quote(*guess) + "?" : std::string(".");
      error(e.value_where, message + " Valid kinds: " + join(kind_names));
      return;
    }
    error(e.value_where, label + " key 'kind' must be one of " + join(kind_names) + "; found " + describe(e.value));
  }

  void read_sha256(const MapEntry& e, const std::string& label, ModuleSpec& module) {
    const std::string expected = "expected the plugin file's SHA-256 as 64 hexadecimal digits";
    if (!e.value.IsScalar()) {
      error(e.value_where, label + " key 'sha256' must be a string; " + expected + "; found " + describe(e.value));
      return;
    }
    std::string digest = e.value.Scalar();
    const auto bad = std::find_if_not(digest.begin(), digest.end(), [](unsigned char c) { return std::isxdigit(c); });
    if (bad != digest.end()) {
      error(e.value_where, label + " sha256 " + quote(digest) + " has a non-hexadecimal character " +
                               quote(std::string(1, *bad)) + " at position " +
                               std::to_string(bad - digest.begin() + 1) + "; " + expected);
      return;
    }
    if (digest.size() != 64) {
      error(e.value_where, label + " sha256 " + quote(digest) + " has " + std::to_string(digest.size()) +
                               " digits; " + expected);
      return;
    }
    std::transform(digest.begin(), digest.end(), digest.begin(), [](unsigned char c) { return std::tolower(c); });
    module.sha256 = std::move(digest);
  }

  void read_inputs(const MapEntry& e, const std::string& label, ModuleSpec& module) {
    if (e.value.IsNull()) return;  // "inputs:" with nothing under it: no inputs
    if (!e.value.IsMap()) {
      error(e.value_where, label + " key 'inputs' must be a map from input port to source "
                                   "('port: module.port' or 'port: {from: module.port, policy: block, capacity: 64}'); "
                                   "found " + describe(e.value));
      return;
    }
    for (const MapEntry& entry : detail::read_map(e.value, file_, "in the inputs of " + label, {}, diagnostics_)) {
      const std::string input_label = "input " + quote(entry.key) + " of " + label;
      if (!std::regex_match(entry.key, port_name_pattern)) {
        error(entry.key_where, label + " input port name " + quote(entry.key) +
                                   " is invalid; expected a letter or '_' followed by letters, digits, '_' or '-'");
        continue;
      }
      InputSpec input;
      input.port = entry.key;
      input.where = entry.key_where;
      if (entry.value.IsScalar()) {
        if (!read_port_ref(entry.value, entry.value_where, input_label, input.from)) continue;
      } else if (entry.value.IsMap()) {
        if (!read_long_input(entry, input_label, input)) continue;
      } else {
        error(entry.value_where, input_label + " must be a source 'module.port' or a map with keys " +
                                     join(input_keys) + "; found " + describe(entry.value));
        continue;
      }
      module.inputs.push_back(std::move(input));
    }
  }

  bool read_long_input(const MapEntry& entry, const std::string& input_label, InputSpec& input) {
    const std::size_t errors_before = diagnostics_.size();
    const auto entries = detail::read_map(entry.value, file_, "in " + input_label, input_keys, diagnostics_);
    if (const MapEntry* from = find_entry(entries, "from")) {
      if (!from->value.IsScalar()) {
        error(from->value_where, input_label + " key 'from' must be a source 'module.port'; found " +
                                     describe(from->value));
      } else {
        read_port_ref(from->value, from->value_where, input_label, input.from);
      }
    } else {
      error(location_or(entry), input_label + " is missing required key 'from' (the source, 'module.port')");
    }
    if (const MapEntry* policy = find_entry(entries, "policy")) {
      const auto parsed = policy->value.IsScalar() ? queue_policy_from_string(policy->value.Scalar()) : std::nullopt;
      if (parsed) {
        input.policy = *parsed;
      } else {
        std::string message = input_label + " has unknown queue policy " + describe(policy->value);
        const auto guess = policy->value.IsScalar() ? nearest(policy->value.Scalar(), policy_names) : std::nullopt;
        message += guess ? "; did you mean " + quote(*guess) + "?" : std::string(".");
        error(policy->value_where, message + " Valid policies: " + join(policy_names));
      }
    }
    if (const MapEntry* capacity = find_entry(entries, "capacity")) {
      const auto frames = detail::to_integer(capacity->value);
      const std::string constraint = "1 <= capacity <= " + std::to_string(max_queue_capacity);
      if (!frames) {
        error(capacity->value_where, input_label + " key 'capacity' must be a whole number of frames (" +
                                         constraint + "); found " + describe(capacity->value));
      } else if (*frames < 1 || *frames > static_cast<std::int64_t>(max_queue_capacity)) {
        error(capacity->value_where, input_label + " capacity = " + capacity->value.Scalar() +
                                         ". Violated constraint: " + constraint);
      } else {
        input.capacity = static_cast<std::size_t>(*frames);
      }
    }
    return diagnostics_.size() == errors_before;
  }

  Location location_or(const MapEntry& entry) const { return where(entry.value, entry.value_where); }

  bool read_port_ref(const YAML::Node& node, const Location& at, const std::string& input_label, PortRef& ref) {
    const std::string& text = node.Scalar();
    ref.where = at;
    const auto dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size() || text.find('.', dot + 1) != std::string::npos) {
      error(at, input_label + " reads from " + quote(text) + ", which is not a port reference; expected "
                              "'module.port' (e.g. 'scanner.range_image')");
      return false;
    }
    ref.module = text.substr(0, dot);
    ref.port = text.substr(dot + 1);
    return true;
  }

  // Needs every module's name, so it runs once all are read.
  void check_references(const std::vector<ModuleSpec>& modules) {
    std::vector<std::string> names;
    for (const auto& m : modules) names.push_back(m.name);
    for (const auto& module : modules) {
      for (const auto& input : module.inputs) {
        const std::string input_label = "input " + quote(input.port) + " of module " + quote(module.name);
        const std::string source = quote(input.from.module + "." + input.from.port);
        if (input.from.module == host_module_name) {
          if (input.from.port != host_health_port)
            error(input.from.where, input_label + " reads from " + source + ", but the host offers only 'brick.health'");
        } else if (input.from.module == module.name) {
          error(input.from.where, input_label + " reads from " + source +
                                      ", the module's own output; a module cannot feed itself");
        } else if (std::find(names.begin(), names.end(), input.from.module) == names.end()) {
          std::string message = input_label + " reads from unknown module " + quote(input.from.module);
          const auto guess = nearest(input.from.module, names);
          message += guess ? "; did you mean " + quote(*guess) + "?" : std::string(".");
          error(input.from.where, message + " Modules: " + join(names) + " (and 'brick' for brick.health)");
        }
      }
    }
  }

  std::string file_;
  std::filesystem::path base_dir_;
  std::vector<Diagnostic> diagnostics_;
  std::vector<std::pair<std::string, Location>> names_;
};

}  // namespace

Manifest parse_manifest_text(std::string_view yaml, std::string file_name, std::filesystem::path base_dir) {
  return ManifestReader(std::move(file_name), std::move(base_dir)).read(yaml);
}

Manifest parse_manifest_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw ManifestError({{{file.string(), 0, 0}, "cannot read the manifest: it is a directory, expected a YAML file"}});
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw ManifestError({{{file.string(), 0, 0}, std::string("cannot read the manifest: ") + std::strerror(err)}});
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ManifestError({{{file.string(), 0, 0}, "cannot read the manifest: read error"}});
  std::filesystem::path dir = std::filesystem::absolute(file, ec).parent_path();
  if (ec) dir = file.parent_path();
  Manifest manifest = parse_manifest_text(text.str(), file.string(), dir);
  manifest.file = file;
  return manifest;
}

}  // namespace sfc::manifest
