// sfc-scene: vehicle scenes for the simulator — randomized inspections and a look at a scene.
//
//   sfc scene random --vehicle sedan --seed 7 -o sedan-7.yaml          # parked and driven anew
//   sfc scene random --vehicle suv --seed 3 --object box:s --remove muffler
//   sfc scene show configs/scenes/pickup.yaml                          # parts, classes, overlaps
//   sfc scene list                                                     # vehicles, objects, zones
//
// A vehicle is a scene file's name in the shipped scenes folder (sedan, suv, pickup, van,
// small_truck, ...) or a path to a scene file. The generator and its ranges: docs/simulator.md.
#include <sfc/core/plugin_library.hpp>
#include <sfc/range/input_error.hpp>
#include <sfc/range/yaml_reader.hpp>
#include <sfc/sim/part_geometry.hpp>
#include <sfc/sim/scene.hpp>
#include <sfc/sim/scene_generator.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace sim = sfc::sim;

namespace {

// A usage error: the message names the option, what was given and what is valid.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::vector<std::string> vehicles_in(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A kind names <scenes>/<kind>.yaml; anything with a '/' or a .yaml ending is a path.
fs::path vehicle_file(const std::string& vehicle, const fs::path& scenes) {
  if (vehicle.find('/') != std::string::npos || fs::path(vehicle).extension() == ".yaml") return vehicle;
  const fs::path file = scenes / (vehicle + ".yaml");
  if (fs::exists(file)) return file;
  const auto names = vehicles_in(scenes);
  const std::string near = sfc::range::nearest_name(vehicle, names);
  throw UsageError("--vehicle " + vehicle + ": no scene " + file.string() + "." +
                   (near.empty() ? "" : " Did you mean '" + near + "'?") + " Vehicles in " + scenes.string() + ": " +
                   (names.empty() ? "none" : join(names)));
}

template <class T>
T parse_field(const std::string& field, const char* what, std::optional<T> (*parse)(std::string_view),
              const std::vector<std::string>& valid, const std::string& spec) {
  if (auto v = parse(field)) return *v;
  throw UsageError("--object " + spec + ": " + what + " '" + field + "' is not one of: " + join(valid) + ", random");
}

// SHAPE:SIZE[:ZONE], each field a name or `random`; `random` alone draws everything.
sim::ObjectRequest parse_object(const std::string& spec) {
  sim::ObjectRequest request;
  if (spec == "random") return request;
  std::vector<std::string> fields;
  std::stringstream in(spec);
  for (std::string f; std::getline(in, f, ':');) fields.push_back(f);
  if (fields.size() < 2 || fields.size() > 3)
    throw UsageError("--object " + spec + ": expected SHAPE:SIZE or SHAPE:SIZE:ZONE (or 'random'), e.g. box:s, pipe:xl:exhaust");
  if (fields[0] != "random")
    request.shape = parse_field<sim::ObjectShape>(fields[0], "shape", sim::object_shape_from_string, sim::object_shape_names(), spec);
  if (fields[1] != "random")
    request.size = parse_field<sim::ObjectSize>(fields[1], "size class", sim::object_size_from_string, sim::object_size_names(), spec);
  if (fields.size() == 3 && fields[2] != "random")
    request.zone = parse_field<sim::ObjectZone>(fields[2], "zone", sim::object_zone_from_string, sim::object_zone_names(), spec);
  return request;
}

std::string vec(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%7.3f %7.3f %7.3f", v.x(), v.y(), v.z());
  return buf;
}

void show(const sim::Scene& scene) {
  const double sensor = scene.trajectory.sensor_height;
  std::printf("scene %s: %zu parts, %zu passes of %.2f m at %.2f m/s, sensor %.3f m above the road\n",
              scene.name.c_str(), scene.parts.size(), scene.trajectory.passes.size(), scene.trajectory.length,
              scene.trajectory.speed, sensor);
  std::printf("%5s  %-26s %-14s %-12s %-23s %-23s %s\n", "id", "name", "class", "kind", "centre (m)", "size (m)", "");
  const std::vector<sim::Box> boxes = sim::part_bounds(scene.parts);
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const sim::Part& p = scene.parts[i];
    const sim::Box& b = boxes[i];
    const bool reachable = b.lo.z() - sensor <= scene.scanner.range_far;
    std::printf("%5u  %-26s %-14s %-12s %s %s %s\n", p.id, p.name.c_str(), sim::to_string(p.part_class),
                p.kind == sim::Part::Kind::plane ? "plane" : "superquadric", vec(b.centre()).c_str(),
                vec(b.hi - b.lo).c_str(), reachable ? "" : "out of the scanner's reach");
  }
  int overlaps = 0;
  for (std::size_t i = 0; i < scene.parts.size(); ++i)
    for (std::size_t j = i + 1; j < scene.parts.size(); ++j)
      if (boxes[i].overlaps(boxes[j]) && sim::parts_overlap(scene.parts[i], scene.parts[j], 0, 0.01)) {
        if (overlaps++ == 0) std::printf("overlapping parts:\n");
        std::printf("  %s and %s\n", scene.parts[i].name.c_str(), scene.parts[j].name.c_str());
      }
  if (overlaps == 0) std::printf("no parts overlap\n");
  if (const auto& g = scene.generated) {
    std::printf("generated from %s, seed %llu: parked %+.3f %+.3f m, %+.2f deg about (%.3f, %.3f)\n", g->vehicle.c_str(),
                static_cast<unsigned long long>(g->seed), g->parking_offset.x(), g->parking_offset.y(),
                g->parking_yaw_deg, g->parking_about.x(), g->parking_about.y());
    if (!g->removed.empty()) std::printf("removed: %s\n", join(g->removed).c_str());
    if (const auto& o = g->foreign_object)
      std::printf("foreign object: id %u, %s, size class %s (%.2f L), zone %s\n", o->id, o->shape.c_str(),
                  o->size_class.c_str(), o->volume_l, o->zone.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Vehicle scenes for the simulator: randomized inspections, and a look at a scene (docs/simulator.md)",
               "sfc scene"};
  app.set_version_flag("--version", "sfc-scene " SFC_VERSION);
  app.require_subcommand(1);
  std::string scenes_dir = (sfc::core::default_config_dir() / "scenes").string();

  CLI::App* random = app.add_subcommand("random", "write a randomized scene of a vehicle: parked, driven, tampered with");
  std::string vehicle, output, object;
  std::uint64_t seed = 1;
  std::vector<std::string> remove;
  sim::GeneratorOptions options;
  random->add_option("--vehicle", vehicle, "vehicle: a scene name in the scenes folder (sedan, suv, ...) or a scene file")
      ->required();
  random->add_option("--seed", seed, "random seed: the same seed gives the same scene")->capture_default_str();
  random->add_option("-o,--output", output, "output scene file (default: standard output)");
  random->add_option("--object", object,
                     "add a foreign object: SHAPE:SIZE[:ZONE] or 'random'; shapes " + join(sim::object_shape_names()) +
                         "; sizes xs s m l xl (0.1 0.25 0.5 1 2 L); zones " + join(sim::object_zone_names()));
  random->add_option("--remove", remove, "take out the part of this name (repeatable)");
  random->add_option("--scenes", scenes_dir, "folder of vehicle scenes")->capture_default_str();
  random->add_option("--lateral-offset", options.lateral_offset, "each pass's offset moves by up to this (m)")
      ->capture_default_str();
  random->add_option("--heading-deg", options.heading_deg, "each pass's heading turns by up to this (degrees)")
      ->capture_default_str();
  random->add_option("--speed-min", options.speed_min, "slowest pass (m/s)")->capture_default_str();
  random->add_option("--speed-max", options.speed_max, "fastest pass (m/s)")->capture_default_str();
  random->add_option("--parking-offset", options.parking_offset, "the vehicle moves by up to this in x and in y (m)")
      ->capture_default_str();
  random->add_option("--parking-yaw-deg", options.parking_yaw_deg, "and turns by up to this (degrees)")
      ->capture_default_str();

  CLI::App* show_cmd = app.add_subcommand("show", "print a scene's parts (id, name, class, centre, size) and overlaps");
  std::string show_file;
  show_cmd->add_option("SCENE", show_file, "scene file, or a vehicle name in the scenes folder")->required();
  show_cmd->add_option("--scenes", scenes_dir, "folder of vehicle scenes")->capture_default_str();

  CLI::App* list = app.add_subcommand("list", "list the vehicles, part classes, object shapes, sizes and zones");
  list->add_option("--scenes", scenes_dir, "folder of vehicle scenes")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    if (list->parsed()) {
      std::printf("vehicles (%s): %s\n", scenes_dir.c_str(), join(vehicles_in(scenes_dir)).c_str());
      std::printf("part classes: %s\n", join(sim::part_class_names()).c_str());
      std::printf("object shapes: %s\n", join(sim::object_shape_names()).c_str());
      std::printf("object sizes: xs (0.1 L), s (0.25 L), m (0.5 L), l (1 L), xl (2 L)\n");
      std::printf("object zones: %s\n", join(sim::object_zone_names()).c_str());
      return 0;
    }
    if (show_cmd->parsed()) {
      show(sim::load_scene(vehicle_file(show_file, scenes_dir)));
      return 0;
    }
    const fs::path file = vehicle_file(vehicle, scenes_dir);
    const sim::Scene base = sim::load_scene(file);
    options.remove = remove;
    if (!object.empty()) options.object = parse_object(object);
    const sim::Scene scene = sim::random_scene(base, file.stem().string(), seed, options);
    const std::string text = sim::to_yaml(scene);
    if (output.empty()) {
      std::cout << text;
    } else {
      std::ofstream out(output, std::ios::binary);
      if (!(out << text)) throw std::runtime_error(output + ": cannot write the file");
      std::fprintf(stderr, "%s: %zu parts, %zu passes", output.c_str(), scene.parts.size(), scene.trajectory.passes.size());
      if (const auto& o = scene.generated->foreign_object)
        std::fprintf(stderr, ", object %s (%s, %.2f L) at %s", o->shape.c_str(), o->size_class.c_str(), o->volume_l,
                     o->zone.c_str());
      std::fprintf(stderr, "\n");
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "sfc scene: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "sfc scene: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sfc scene: " << e.what() << "\n";
    return 1;
  }
}
