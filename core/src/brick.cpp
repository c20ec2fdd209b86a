#include "sfc/core/brick.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <thread>

#include "sfc/core/frame_pool.hpp"
#include "sfc/core/log.hpp"
#include "sfc/frame_layout.hpp"
#include "sfc/manifest/config_schema.hpp"
#include "sfc/manifest/suggest.hpp"

namespace sfc::core {
namespace {

using manifest::Diagnostic;

uint32_t kind_of(manifest::ModuleKind k) {
  switch (k) {
    case manifest::ModuleKind::sensor: return SFC_KIND_SENSOR;
    case manifest::ModuleKind::fusion: return SFC_KIND_FUSION;
    case manifest::ModuleKind::comms: return SFC_KIND_COMMS;
  }
  return 0;
}

std::vector<std::string> port_names(const sfc_port* ports, uint32_t n) {
  std::vector<std::string> names;
  for (uint32_t i = 0; i < n; ++i) names.emplace_back(ports[i].name);
  return names;
}

int find_port(const sfc_port* ports, uint32_t n, std::string_view name) {
  for (uint32_t i = 0; i < n; ++i)
    if (name == ports[i].name) return static_cast<int>(i);
  return -1;
}

std::string list(const std::vector<std::string>& names) {
  if (names.empty()) return "(none)";
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// `what` names the port as the manifest wrote it ("input 'inn'"); `name` is the bare port name.
std::string unknown_port_message(const std::string& what, const std::string& name,
                                 const std::vector<std::string>& valid) {
  std::string m = what + " does not exist";
  if (auto near = manifest::nearest(name, valid)) m += "; did you mean '" + *near + "'?";
  return m + " Valid: " + list(valid);
}

bool types_compatible(uint32_t produced, uint32_t accepted) {
  return accepted == SFC_FRAME_ANY || produced == SFC_FRAME_ANY || produced == accepted;
}

// A config string whose schema says "format": "path" (alone, or as the items of an array) is
// taken relative to the manifest's directory, so a brick's files travel with its manifest.
void resolve_path(nlohmann::json& value, const std::filesystem::path& base) {
  if (!value.is_string() || value.get<std::string>().empty()) return;
  std::filesystem::path p = value.get<std::string>();
  if (p.is_relative()) value = (base / p).lexically_normal().string();
}

void resolve_paths(nlohmann::json& config, const nlohmann::json& schema, const std::filesystem::path& base) {
  if (!config.is_object() || !schema.contains("properties")) return;
  for (const auto& [key, sub] : schema["properties"].items()) {
    if (!config.contains(key)) continue;
    auto& value = config[key];
    if (sub.value("format", "") == "path") {
      resolve_path(value, base);
    } else if (value.is_array() && sub.contains("items") && sub["items"].value("format", "") == "path") {
      for (auto& item : value) resolve_path(item, base);
    } else if (value.is_object()) {
      resolve_paths(value, sub, base);
    }
  }
}

// Producers before consumers; the manifest reader has already refused cycles.
std::vector<size_t> topological_order(const manifest::Manifest& m) {
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < m.modules.size(); ++i) index[m.modules[i].name] = i;
  std::vector<int> state(m.modules.size(), 0);
  std::vector<size_t> order;
  auto visit = [&](auto&& self, size_t i) -> void {
    if (state[i]) return;
    state[i] = 1;
    for (const auto& in : m.modules[i].inputs)
      if (auto it = index.find(in.from.module); it != index.end()) self(self, it->second);
    order.push_back(i);
  };
  for (size_t i = 0; i < m.modules.size(); ++i) visit(visit, i);
  return order;
}

}  // namespace

Brick::Brick(manifest::Manifest m) : manifest_(std::move(m)) {
  context_.brick_id = manifest_.brick_id;
  context_.supervision = manifest_.supervision;
}

Brick::~Brick() {
  abort();
  for (auto& m : modules_) m->join();
  close_health();
}

std::unique_ptr<Brick> Brick::build(const manifest::Manifest& manifest, bool create_instances) {
  std::unique_ptr<Brick> brick(new Brick(manifest));
  const auto& m = brick->manifest_;
  std::vector<Diagnostic> problems;
  auto problem = [&](const manifest::Location& where, std::string message) {
    problems.push_back({where, std::move(message)});
  };

  std::vector<std::filesystem::path> search = m.plugin_paths;
  search.push_back(default_plugin_dir());

  // Load and configure every module, in producer-first order.
  std::map<std::string, ModuleRunner*> by_name;
  for (size_t i : topological_order(m)) {
    const auto& spec = m.modules[i];
    std::shared_ptr<PluginLibrary> lib;
    try {
      lib = PluginLibrary::open(find_plugin(spec.plugin, search), spec.sha256);
    } catch (const std::exception& e) {
      problem(spec.plugin_where, "module '" + spec.name + "': " + e.what());
      continue;
    }
    const auto& d = lib->descriptor();
    if (d.kind != kind_of(spec.kind)) {
      problem(spec.where, "module '" + spec.name + "' is declared kind " + std::string(manifest::to_string(spec.kind)) +
                              " but plugin '" + d.name + "' (" + lib->path().string() + ") is a " +
                              std::string(kind_name(d.kind)) + " plugin; valid: kind: " + std::string(kind_name(d.kind)) +
                              ", or a " + std::string(manifest::to_string(spec.kind)) + " plugin");
      continue;
    }
    std::string config_json;
    try {
      auto config = manifest::validate_config(spec.config, lib->config_schema(), spec.config_where, spec.name);
      resolve_paths(config, lib->config_schema(), m.base_dir);
      config_json = config.dump();
    } catch (const manifest::ManifestError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
      continue;
    } catch (const nlohmann::json::exception& e) {
      // The manifest's text is checked to be UTF-8; a path resolved against a folder whose name is
      // not UTF-8 still can be, and JSON cannot carry it to the plugin.
      problem(spec.config_where, "module '" + spec.name + "' config cannot be handed to the plugin as JSON (" +
                                     e.what() + "); every text in it, resolved paths included, must be UTF-8");
      continue;
    }
    brick->modules_.push_back(std::make_unique<ModuleRunner>(spec, lib, std::move(config_json), brick->context_));
    by_name[spec.name] = brick->modules_.back().get();
  }

  // Wire inputs to outputs.
  for (auto& runner : brick->modules_) {
    const auto& spec = *m.find(runner->name());
    const auto& d = runner->descriptor();
    for (const auto& in : spec.inputs) {
      int input = find_port(d.inputs, d.input_count, in.port);
      if (input < 0) {
        problem(in.where, "module '" + spec.name + "': " +
                              unknown_port_message("input '" + in.port + "'", in.port, port_names(d.inputs, d.input_count)) +
                              " (inputs of plugin '" + d.name + "')");
        continue;
      }
      uint32_t accepted = d.inputs[input].frame_type;
      size_t queue = runner->add_input(static_cast<uint32_t>(input), in.policy, in.capacity);
      if (in.from.module == "brick") {
        if (!types_compatible(SFC_FRAME_HEALTH, accepted)) {
          problem(in.from.where, "module '" + spec.name + "' input '" + in.port + "' accepts " +
                                     layout::type_name(accepted) + " frames but brick.health carries health frames");
          continue;
        }
        runner->inbox().add_producer();
        brick->health_consumers_.push_back({&runner->inbox(), queue});
        continue;
      }
      auto src = by_name.find(in.from.module);
      if (src == by_name.end()) continue;  // its own load failed: already reported
      const auto& sd = src->second->descriptor();
      int output = find_port(sd.outputs, sd.output_count, in.from.port);
      if (output < 0) {
        problem(in.from.where, "module '" + spec.name + "' input '" + in.port + "': " +
                                   unknown_port_message("output '" + in.from.module + "." + in.from.port + "'", in.from.port, port_names(sd.outputs, sd.output_count)) +
                                   " (outputs of plugin '" + sd.name + "')");
        continue;
      }
      uint32_t produced = sd.outputs[output].frame_type;
      if (!types_compatible(produced, accepted)) {
        problem(in.from.where, "module '" + spec.name + "' input '" + in.port + "' accepts " +
                                   layout::type_name(accepted) + " frames but '" + in.from.module + "." + in.from.port +
                                   "' produces " + layout::type_name(produced) + " frames");
        continue;
      }
      src->second->connect(static_cast<uint32_t>(output), runner->inbox(), queue, accepted);
    }
  }
  if (!problems.empty()) throw manifest::ManifestError(std::move(problems));

  // Create the instances last, so a manifest error never runs plugin code.
  if (!create_instances) return brick;
  for (auto& runner : brick->modules_) {
    if (auto why = runner->create()) {
      const auto& spec = *m.find(runner->name());
      problems.push_back({spec.config_where.line ? spec.config_where : spec.where,
                          "module '" + spec.name + "': plugin '" + runner->descriptor().name +
                              "' refused its configuration: " + *why});
    }
  }
  if (!problems.empty()) throw manifest::ManifestError(std::move(problems));
  brick->health_open_ = true;
  return brick;
}

std::optional<std::string> Brick::start() {
  started_at_ = std::chrono::steady_clock::now();
  next_health_ = started_at_;
  started_ = true;
  // Consumers first: walk the producer-first order backwards.
  for (auto it = modules_.rbegin(); it != modules_.rend(); ++it) {
    (*it)->launch();
    if (auto why = (*it)->wait_started()) {
      std::string message = "module '" + (*it)->name() + "' failed to start: " + *why;
      // Modules not yet launched hold producer slots downstream: retire them without running.
      for (auto rest = std::next(it); rest != modules_.rend(); ++rest) (*rest)->retire();
      request_stop();
      for (auto& m : modules_) m->join();
      return message;
    }
    log::debug("module started", {{"module", (*it)->name()}});
  }
  return std::nullopt;
}

void Brick::request_stop() {
  close_health();
  for (auto& m : modules_) m->request_stop();
}

void Brick::abort() {
  close_health();
  for (auto& m : modules_) m->abort();
}

bool Brick::finished() const {
  return std::all_of(modules_.begin(), modules_.end(), [](const auto& m) { return m->finished(); });
}

bool Brick::wait(std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!finished()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    supervise();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (auto& m : modules_) m->join();
  return true;
}

void Brick::supervise() {
  auto now = std::chrono::steady_clock::now();
  for (auto& m : modules_) m->check_watchdog(now);
  // Once every sensor has ended its stream, health stops too, so the brick can drain and end.
  if (started_ && health_open_ &&
      std::all_of(modules_.begin(), modules_.end(), [](const auto& m) { return !m->is_source() || m->finished(); })) {
    emit_health();
    close_health();
  }
  if (started_ && health_open_ && manifest_.health_period_s > 0 && now >= next_health_) {
    next_health_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(manifest_.health_period_s));
    emit_health();
  }
}

std::vector<ModuleHealth> Brick::health() {
  std::vector<ModuleHealth> out;
  for (auto& m : modules_) out.push_back(m->health(false));
  return out;
}

void Brick::emit_health() {
  std::vector<ModuleHealth> snapshot;
  for (auto& m : modules_) snapshot.push_back(m->health(true));
  for (const auto& h : snapshot)
    log_health(log::Level::debug, "health", h);
  if (health_consumers_.empty()) return;
  auto l = *layout::health(static_cast<uint32_t>(snapshot.size()));
  sfc_frame* f = frames::create(SFC_FRAME_HEALTH, l.total);
  if (!f) return;
  auto* header = static_cast<sfc_health*>(f->payload);
  header->count = static_cast<uint32_t>(snapshot.size());
  header->reserved = 0;
  header->uptime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at_).count();
  auto* rows = reinterpret_cast<sfc_module_health*>(static_cast<char*>(f->payload) + l.items.offset);
  auto copy = [](char* dst, size_t cap, const std::string& s) {
    size_t n = std::min(s.size(), cap - 1);
    std::memcpy(dst, s.data(), n);
    dst[n] = 0;
  };
  for (size_t i = 0; i < snapshot.size(); ++i) {
    const auto& h = snapshot[i];
    sfc_module_health& r = rows[i];
    std::memset(&r, 0, sizeof r);
    copy(r.module, sizeof r.module, h.module);
    copy(r.plugin, sizeof r.plugin, h.plugin);
    copy(r.state, sizeof r.state, state_name(h.state));
    r.frames_in = h.frames_in;
    r.frames_out = h.frames_out;
    r.drops = h.drops;
    r.errors = h.errors;
    r.restarts = h.restarts;
    r.queue_depth = static_cast<uint32_t>(h.queue_depth);
    r.queue_capacity = static_cast<uint32_t>(h.queue_capacity);
    r.latency_mean_us = h.latency_mean_us;
    r.latency_max_us = h.latency_max_us;
    copy(r.last_error, sizeof r.last_error, h.last_error);
  }
  copy(f->brick_id, sizeof f->brick_id, manifest_.brick_id);
  copy(f->source, sizeof f->source, "brick.health");
  f->sequence = ++health_sequence_;
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  f->timestamp_ns = int64_t{ts.tv_sec} * 1000000000 + ts.tv_nsec;
  for (size_t i = 1; i < health_consumers_.size(); ++i) frames::retain(f);
  for (const auto& c : health_consumers_)
    if (!c.inbox->push(c.input, f)) frames::release(f);
}

void Brick::close_health() {
  if (!health_open_) return;
  health_open_ = false;
  for (const auto& c : health_consumers_) c.inbox->producer_done();
}

}  // namespace sfc::core
