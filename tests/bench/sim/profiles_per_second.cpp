// Simulated profiles per second of CPU time on one core, per shipped scene, against the target of 20x the
// scanner's 500 profiles/s (10 000/s). Prints figures; never fails on time.
//
//   bench_sim_profiles [--profiles N] [SCENE.yaml ...]
#include <sfc/sim/simulator.hpp>

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

// Thread CPU time: on a shared machine wall time measures the other processes too.
static double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

int main(int argc, char** argv) {
  std::size_t profiles = 3000;
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--profiles") == 0 && i + 1 < argc) {
      profiles = std::stoul(argv[++i]);
    } else {
      scenes.emplace_back(argv[i]);
    }
  }
  if (scenes.empty())
    for (const char* name : {"sedan_exhaust.yaml", "axle_fuel_tank.yaml", "foreign_object.yaml"})
      scenes.push_back(std::string(SFC_SCENES_DIR) + "/" + name);
  std::printf("%-16s %10s %10s %12s %10s %8s\n", "scene", "triangles", "build_ms", "profiles/s", "x_500/s", "measured");
  for (const std::string& file : scenes) {
    const auto t0 = std::chrono::steady_clock::now();
    const sfc::sim::Simulator sim(sfc::sim::load_scene(file), 1);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = cpu_seconds();
    sfc::sim::SimulatedProfile profile;
    std::size_t measured = 0, done = 0;
    // Walk the passes in order, as the live sensor does, until `profiles` are simulated.
    for (std::size_t pass = 0; done < profiles; pass = (pass + 1) % sim.pass_count())
      for (std::size_t i = 0; i < sim.profiles_per_pass() && done < profiles; ++i, ++done) {
        sim.simulate_profile(pass, i, profile);
        for (std::uint8_t s : profile.status) measured += s == 0;
      }
    const double rate = double(done) / (cpu_seconds() - c1);
    std::printf("%-16s %10zu %10.1f %12.0f %10.1f %7.1f%%\n", sim.scene().name.c_str(), sim.caster().triangle_count(),
                std::chrono::duration<double, std::milli>(t1 - t0).count(), rate, rate / 500.0,
                100.0 * double(measured) / double(done * static_cast<std::size_t>(sim.scene().scanner.columns)));
  }
  return 0;
}
