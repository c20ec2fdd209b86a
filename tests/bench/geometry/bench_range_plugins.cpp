// Figures for docs/benchmarks.md: the range-mesh and segment plugins' process() calls as the brick
// makes them, on the simulator's range images. The plugins are loaded from their shared libraries
// with the host's loader, configured through their schemas (defaults filled as a manifest would),
// and fed range-image frames built the way the sim-scanner plugin builds them (512 profiles, one
// pose per profile). Each call is timed in wall-clock and in the calling thread's CPU time; the
// frames come from the host's frame pool. No queues, no threads: one core, what a stage costs.
//
//   bench_range_plugins [--scene FILE] [--calibration FILE] [--plugins DIR] [--pass N]
//                       [--profiles 512] [--repeat 3] [--images N]
//
// Per image it prints the vertex and triangle counts, the parts found and a checksum of each
// stage's output payload (FNV-1a), so two builds can be compared for identical results.
#include <sfc/core/frame_pool.hpp>
#include <sfc/core/plugin_library.hpp>
#include <sfc/manifest/config_schema.hpp>
#include <sfc/range/calibration.hpp>
#include <sfc/sim/simulator.hpp>
#include <yaml-cpp/yaml.h>

#include "bench_clock.hpp"
#include "sfc/plugin.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using sfc::geometry::bench::cpu_ms;
using sfc::geometry::bench::median;

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A minimal host: frames from the host's pool, emitted frames kept for the caller, errors printed.
struct BenchHost {
  sfc_host raw{};
  const char* name;
  sfc_frame* emitted = nullptr;
  std::string error;

  explicit BenchHost(const char* module_name) : name(module_name) {
    raw.struct_size = sizeof raw;
    raw.abi_major = SFC_ABI_MAJOR, raw.abi_minor = SFC_ABI_MINOR;
    raw.context = this;
    raw.brick_id = "bench";
    raw.module_name = name;
    raw.frame_create = [](void*, uint32_t type, uint64_t size) { return sfc::core::frames::create(type, size); };
    raw.frame_retain = &sfc::core::frames::retain;
    raw.frame_release = &sfc::core::frames::release;
    raw.emit = [](void* c, uint32_t, sfc_frame* f) {
      auto* self = static_cast<BenchHost*>(c);
      if (self->emitted) sfc::core::frames::release(self->emitted);
      self->emitted = f;
      return SFC_OK;
    };
    raw.log = [](void*, sfc_log_level, const char*) {};
    raw.set_error = [](void* c, const char* m) { static_cast<BenchHost*>(c)->error = m; };
    raw.stop_requested = [](void*) { return 0; };
    raw.now_ns = [](void*) { return int64_t{1}; };
  }
  sfc_frame* take() { return std::exchange(emitted, nullptr); }
};

struct Plugin {
  std::shared_ptr<sfc::core::PluginLibrary> lib;
  BenchHost host;
  void* instance = nullptr;

  Plugin(const std::string& dir, const char* name, const std::string& config_yaml) : host(name) {
    lib = sfc::core::PluginLibrary::open(std::filesystem::path(dir) / (std::string(name) + ".so"));
    const nlohmann::json config =
        sfc::manifest::validate_config(YAML::Load(config_yaml), lib->config_schema(), {"bench", 0, 0}, name);
    if (lib->descriptor().create(&host.raw, config.dump().c_str(), &instance) != SFC_OK)
      throw std::runtime_error(std::string(name) + ": create failed: " + host.error);
    if (lib->descriptor().start(instance) != SFC_OK) throw std::runtime_error(std::string(name) + ": " + host.error);
  }
  ~Plugin() {
    if (!instance) return;
    lib->descriptor().stop(instance);
    lib->descriptor().destroy(instance);
  }
  // One process() call; returns the emitted frame (caller releases) and adds its times.
  sfc_frame* process(const sfc_frame* in, std::vector<double>& wall, std::vector<double>& cpu) {
    const double w0 = wall_ms(), c0 = cpu_ms();
    const sfc_status s = lib->descriptor().process(instance, 0, in);
    cpu.push_back(cpu_ms() - c0), wall.push_back(wall_ms() - w0);
    if (s != SFC_OK) throw std::runtime_error(std::string(host.name) + ": process failed: " + host.error);
    sfc_frame* out = host.take();
    if (!out) throw std::runtime_error(std::string(host.name) + ": emitted nothing");
    return out;
  }
};

// FNV-1a over a mesh frame's arrays (not the payload: the padding between arrays is not written).
void fnv1a(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
}
std::uint64_t checksum(const sfc_frame* f) {
  const sfc::MeshView v(*f);
  std::uint64_t h = 1469598103934665603ull;
  fnv1a(h, v.positions().data(), v.positions().size_bytes());
  fnv1a(h, v.normals().data(), v.normals().size_bytes());
  fnv1a(h, v.indices().data(), v.indices().size_bytes());
  fnv1a(h, v.vertex_labels().data(), v.vertex_labels().size_bytes());
  fnv1a(h, v.face_labels().data(), v.face_labels().size_bytes());
  return h;
}

sfc_pose to_pose(const Eigen::Isometry3d& t) {  // as the sim-scanner plugin converts its poses
  Eigen::Quaterniond q(t.linear());
  return {{t.translation().x(), t.translation().y(), t.translation().z()}, {q.w(), q.x(), q.y(), q.z()}};
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene = SFC_BENCH_SCENES_DIR "/sedan_exhaust.yaml";
  std::string calibration = SFC_BENCH_CONFIGS_DIR "/calibration/sim-ranger.yaml";
  std::string plugins = SFC_BENCH_PLUGIN_DIR;
  int pass = 0, profiles_per_image = 512, repeat = 3, max_images = 1000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--scene") scene = argv[i + 1];
    else if (a == "--calibration") calibration = argv[i + 1];
    else if (a == "--plugins") plugins = argv[i + 1];
    else if (a == "--pass") pass = std::atoi(argv[i + 1]);
    else if (a == "--profiles") profiles_per_image = std::atoi(argv[i + 1]);
    else if (a == "--repeat") repeat = std::atoi(argv[i + 1]);
    else if (a == "--images") max_images = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr,
                   "unknown option %s; valid: --scene FILE --calibration FILE --plugins DIR --pass N --profiles N "
                   "--repeat R --images N\n",
                   argv[i]);
      return 2;
    }
  }
  if (pass < 0 || profiles_per_image < 8 || repeat < 1 || max_images < 1) {
    std::fprintf(stderr, "pass = %d, profiles = %d, repeat = %d, images = %d. Violated constraint: pass >= 0, "
                 "profiles >= 8, repeat >= 1, images >= 1\n", pass, profiles_per_image, repeat, max_images);
    return 2;
  }
  try {
    const sfc::sim::Simulator simulator(sfc::sim::load_scene(scene), 1);
    if (static_cast<std::size_t>(pass) >= simulator.pass_count()) {
      std::fprintf(stderr, "--pass %d: the scene has %zu passes (valid: 0-%zu)\n", pass, simulator.pass_count(),
                   simulator.pass_count() - 1);
      return 2;
    }
    const auto scan = simulator.simulate_pass(static_cast<std::size_t>(pass));
    const auto width = static_cast<uint32_t>(scan.range.width());
    const auto bins = static_cast<uint16_t>(simulator.geometry().model().bins);

    Plugin mesher(plugins, "range-mesh", "calibration: " + calibration);
    Plugin segmenter(plugins, "segment", "{}");

    std::vector<double> mw, mc, sw, sc;  // all calls
    double sum_mw = 0, sum_mc = 0, sum_sw = 0, sum_sc = 0;
    int images = 0;
    std::printf("range-mesh + segment process() on %s pass %d, %d-profile images, best of %d per image\n",
                scene.c_str(), pass, profiles_per_image, repeat);
    for (std::size_t first = 0; first + 64 <= scan.range.profiles() && images < max_images;
         first += static_cast<std::size_t>(profiles_per_image), ++images) {
      const auto count = static_cast<uint32_t>(
          std::min<std::size_t>(static_cast<std::size_t>(profiles_per_image), scan.range.profiles() - first));
      sfc::RangeImageOut image(&mesher.host.raw, width, count, bins, sfc::sim::Simulator::kNoMeasurement, true);
      std::copy_n(scan.range.codes().begin() + static_cast<std::ptrdiff_t>(first * width),
                  static_cast<std::size_t>(count) * width, image.range().begin());
      for (uint32_t p = 0; p < count; ++p) image.profile_poses()[p] = to_pose(scan.poses[first + p]);
      image.set_pose(image.profile_poses()[0]);
      image.set_frame_id(static_cast<uint64_t>(images + 1));
      sfc_frame* in = image.release();

      std::vector<double> w1, c1, w2, c2;
      std::uint64_t mesh_sum = 0, parts_sum = 0;
      std::size_t vertices = 0, triangles = 0, parts = 0;
      for (int r = 0; r < repeat; ++r) {
        sfc_frame* mesh = mesher.process(in, w1, c1);
        sfc_frame* labeled = segmenter.process(mesh, w2, c2);
        const auto* h = static_cast<const sfc_mesh*>(labeled->payload);
        vertices = h->vertex_count, triangles = h->triangle_count;
        const sfc::MeshView view(*labeled);
        std::set<int32_t> labels(view.vertex_labels().begin(), view.vertex_labels().end());
        labels.erase(-1);
        parts = labels.size();
        const std::uint64_t a = checksum(mesh), b = checksum(labeled);
        if (r > 0 && (a != mesh_sum || b != parts_sum)) std::printf("  WARNING: repeat %d gave another result\n", r);
        mesh_sum = a, parts_sum = b;
        sfc::core::frames::release(mesh);
        sfc::core::frames::release(labeled);
      }
      sfc::core::frames::release(in);
      const auto best = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
      std::printf("  profiles %zu-%zu: %zu vertices, %zu triangles, %zu parts; range-mesh %.1f ms wall / %.1f CPU, "
                  "segment %.1f / %.1f; checksums mesh %016llx parts %016llx\n",
                  first, first + count - 1, vertices, triangles, parts, best(w1), best(c1), best(w2), best(c2),
                  static_cast<unsigned long long>(mesh_sum), static_cast<unsigned long long>(parts_sum));
      if (count == static_cast<uint32_t>(profiles_per_image)) {  // full images only in the summary
        sum_mw += best(w1), sum_mc += best(c1), sum_sw += best(w2), sum_sc += best(c2);
        mw.insert(mw.end(), w1.begin(), w1.end()), mc.insert(mc.end(), c1.begin(), c1.end());
        sw.insert(sw.end(), w2.begin(), w2.end()), sc.insert(sc.end(), c2.begin(), c2.end());
      }
    }
    if (mw.empty()) {
      std::printf("no full %d-profile image in this pass\n", profiles_per_image);
      return 0;
    }
    std::printf("full images, median of all calls (ms, wall / CPU): range-mesh %.1f / %.1f, segment %.1f / %.1f, "
                "together %.1f / %.1f (target < 50 wall)\n",
                median(mw), median(mc), median(sw), median(sc), median(mw) + median(sw), median(mc) + median(sc));
    const double n = static_cast<double>(mw.size()) / repeat;
    std::printf("full images, mean of each image's best (ms, wall / CPU): range-mesh %.1f / %.1f, segment %.1f / %.1f\n",
                sum_mw / n, sum_mc / n, sum_sw / n, sum_sc / n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_range_plugins: %s\n", e.what());
    return 1;
  }
  return 0;
}
