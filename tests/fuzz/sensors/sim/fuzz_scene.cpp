// Fuzz harness: a scene file (sfc::sim::parse_scene, what load_scene and a scan's ground_truth.yaml
// go through). Bad input is an sfc::range::InputError; nothing else may escape. A scene that loads
// must write back (to_yaml) and load again.
#include <cstdint>
#include <string>

#include "sfc/range/input_error.hpp"
#include "sfc/sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sfc::sim::Scene scene = sfc::sim::parse_scene(text, "fuzz-scene.yaml");
    (void)sfc::sim::parse_scene(sfc::sim::to_yaml(scene), "fuzz-scene-again.yaml");
  } catch (const sfc::range::InputError&) {
  }
  return 0;
}
