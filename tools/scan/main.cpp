// sfc-scan: simulate sheet-of-light passes under a scene and write a scan directory.
//
//   sfc scan configs/scenes/sedan_exhaust.yaml --passes 2 --seed 7 -o out/sedan
//
// Writes the documented scan format (docs/scan-format.md): range images, calibration, true and
// nominal poses per profile, per-pixel part ids and status, and the scene's true parameters.
#include <sfc/range/image_files.hpp>
#include <sfc/range/input_error.hpp>
#include <sfc/range/scan_format.hpp>
#include <sfc/sim/simulator.hpp>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"Simulate sheet-of-light scans of an undercarriage scene (docs/simulator.md)", "sfc scan"};
  app.set_version_flag("--version", "sfc-scan " SFC_VERSION);
  std::string scene_file, output;
  std::size_t passes = 0;
  std::uint64_t seed = 1;
  bool png = false;
  app.add_option("SCENE", scene_file, "scene file (YAML)")->required();
  app.add_option("--passes", passes, "number of passes to simulate (default: all the scene lists)");
  app.add_option("--seed", seed, "random seed; the same seed gives byte-identical output")->capture_default_str();
  app.add_option("-o,--output", output, "output scan directory")->required();
  app.add_flag("--png", png, "also write each pass's range image as a 16-bit PNG (pass-NN/range.png)");
  CLI11_PARSE(app, argc, argv);

  try {
    const auto start = std::chrono::steady_clock::now();
    sfc::sim::Simulator sim(sfc::sim::load_scene(scene_file), seed);
    const std::size_t available = sim.pass_count();
    if (passes == 0) passes = available;
    if (passes > available) {
      std::cerr << "sfc scan: --passes = " << passes << ". Violated constraint: 1 <= passes <= " << available
                << " (" << scene_file << " lists " << available << " passes under trajectory.passes)\n";
      return 2;
    }
    const bool progress = isatty(STDERR_FILENO) != 0;
    sfc::range::Scan scan = sim.simulate(0);
    std::size_t measured = 0;
    for (std::size_t k = 0; k < passes; ++k) {
      if (progress) std::fprintf(stderr, "\rsfc scan: pass %zu of %zu ...", k + 1, passes);
      scan.passes.push_back(sim.simulate_pass(k));
      measured += scan.passes.back().range.measured_count();
    }
    if (progress) std::fprintf(stderr, "\r\033[K");
    sfc::range::write_scan(output, scan, sfc::sim::to_yaml(sim.scene()));
    if (png)
      for (const auto& pass : scan.passes)
        sfc::range::write_png16(std::filesystem::path(output) / pass.name / "range.png", pass.range);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t profiles = passes * sim.profiles_per_pass();
    const std::size_t pixels = profiles * static_cast<std::size_t>(sim.scene().scanner.columns);
    std::printf("%s: %zu passes x %zu profiles x %d columns, %.1f %% measured, %.2f s -> %s\n",
                sim.scene().name.c_str(), passes, sim.profiles_per_pass(), sim.scene().scanner.columns,
                pixels ? 100.0 * double(measured) / double(pixels) : 0.0, seconds, output.c_str());
    return 0;
  } catch (const sfc::range::InputError& e) {
    std::cerr << "sfc scan: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "sfc scan: " << e.what() << "\n";
    return 1;
  }
}
