// Scene: a simulated undercarriage and how it is scanned, read from a YAML scene file.
//
// A scene holds the parts (superquadrics with tapering and bending, or bounded planes, each with
// a part id and a part class that benchmarks group by), the scanner model, the noise model and the
// robot's trajectory (passes and bumps); a scene made by the scene generator also records what the
// generator did (scene_generator.hpp).
// Every field and its default is documented in docs/simulator.md; configs/scenes/ has examples.
// Errors name file:line:column, what was found and what is valid, and an unknown key names the
// nearest valid one, in the style of the brick manifest.
//
//   sfc::sim::Scene scene = sfc::sim::load_scene("configs/scenes/sedan_exhaust.yaml");
//   for (const sfc::sim::Part& part : scene.parts) std::cout << part.id << " " << part.name << "\n";
//   std::string truth = sfc::sim::to_yaml(scene);   // the same format, loadable again
#pragma once

#include <sfc/superquadric/model.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sfc::sim {

// A bounded, two-sided rectangle: `size` along `axis` and along normal x axis.
struct Plane {
  Eigen::Vector3d center{0, 0, 0};
  Eigen::Vector3d normal{0, 0, 1};  // unit
  Eigen::Vector3d axis{1, 0, 0};    // unit, orthogonal to normal
  Eigen::Vector2d size{1, 1};       // full extents (m) along axis and normal x axis
};

// What a part is, by shape and role: the small fixed vocabulary benchmarks group results by
// (docs/simulator.md has the table). A scene file's `class:`; absent, a plane is a sheet and a
// superquadric is unknown.
enum class PartClass : std::uint8_t {
  unknown,
  sheet,           // floor pans, heat shields, wheel-house walls: bounded planes and thin panels
  pipe,            // straight tubes: exhaust pipes, propeller shafts
  bent_pipe,       // bent tubes: front pipes, tail pipes, pipes arching over an axle
  can,             // catalytic converters, resonators, particulate filters
  muffler,         // silencers, usually tapered
  tank,            // fuel tanks
  box,             // oil pans, gearboxes, battery boxes
  rail,            // frame rails, cross members, subframes
  axle,            // axle beams and housings, twist beams, half shafts
  differential,
  suspension,      // control and trailing arms, leaf springs, shock absorbers
  wheel,           // road wheels and spare wheels
  foreign_object,  // not part of the vehicle: what the threat check must find
};
const char* to_string(PartClass part_class);
std::optional<PartClass> part_class_from_string(std::string_view name);
// Every class name, in the enum's order (for messages and listings).
const std::vector<std::string>& part_class_names();

struct Part {
  enum class Kind { superquadric, plane };
  std::uint16_t id = 1;  // >= 1; 0 means "no part" in the ground truth
  std::string name;
  PartClass part_class = PartClass::unknown;
  Kind kind = Kind::superquadric;
  superquadric::Parameters superquadric;
  Plane plane;
  // Probability that a lit point of this part throws a specular inter-reflection the camera
  // sees instead of the true point (polished pipes, heat shields).
  double specular = 0;
};

// Sheet-of-light scanner: laser fan in the sensor's x-z plane, camera `baseline` behind it.
struct ScannerModel {
  int columns = 512;
  int bins = 256;
  int codes_per_bin = 1;          // > 1: sub-bin peak precision
  double field_of_view_deg = 90;  // full fan angle
  double baseline = 0.2;          // m, laser to camera along -y
  double range_near = 0.1;        // m, range window along each fan ray
  double range_far = 0.6;
  double profile_rate = 500;      // profiles/s
};

struct NoiseModel {
  double range_sigma = 0.0005;    // m, Gaussian noise on the range along the ray
  double dropout = 0.001;         // probability a pixel returns nothing
  double grazing_limit_deg = 80;  // incidence angles beyond this return nothing
  bool inter_reflections = true;  // honour parts' `specular`
};

// A bump (height > 0) or hole (height < 0) the robot drives over, by distance along each pass.
// Over [at, at + length] it adds height * w, pitch_deg * sin(2 pi s') and roll_deg * w, with
// s' = (s - at) / length and w = (1 - cos(2 pi s')) / 2.
struct Bump {
  double at = 0;
  double length = 0.1;
  double height = 0;
  double pitch_deg = 0;
  double roll_deg = 0;
};

struct PassPlan {
  PassPlan() = default;
  PassPlan(double lateral_offset_m, double heading, std::optional<double> speed_m_s = std::nullopt)
      : lateral_offset(lateral_offset_m), heading_deg(heading), speed(speed_m_s) {}
  double lateral_offset = 0;    // m, to the left of the travel direction
  double heading_deg = 0;       // added to the trajectory's heading
  std::optional<double> speed;  // m/s; unset: the trajectory's speed
};

struct Trajectory {
  double speed = 0.5;            // m/s
  double sensor_height = 0.1;    // m, laser origin above the ground
  Eigen::Vector2d start{0, 0};   // world xy where the centre pass starts
  double heading_deg = 0;        // travel direction, counter-clockwise from world +x
  double length = 1.0;           // m driven per pass
  std::vector<PassPlan> passes{PassPlan{}};
  std::vector<Bump> bumps;
};

// What the scene generator did to a vehicle's scene (informational: the simulator ignores it;
// benchmarks read it as ground truth). Parking moved every nominal part p to
// about + offset + Rz(yaw) (p - about), in the world's xy plane.
struct GeneratedRecord {
  std::string vehicle;                   // the vehicle scene's kind (sedan, suv, ...)
  std::uint64_t seed = 0;
  Eigen::Vector2d parking_offset{0, 0};  // m
  double parking_yaw_deg = 0;
  Eigen::Vector2d parking_about{0, 0};   // the vehicle's centre in the nominal scene
  std::vector<std::string> removed;      // names of parts taken out (missing-part scenario)
  struct ForeignObject {
    std::uint16_t id = 0;                // the object's part id
    std::string shape;                   // box, pipe, flat_package, ball, brick
    std::string size_class;              // xs, s, m, l, xl
    std::string zone;                    // floor, exhaust, rail, wheel_arch
    double volume_l = 0;                 // litres
  };
  std::optional<ForeignObject> foreign_object;
};

struct Scene {
  std::string name;
  std::vector<Part> parts;
  ScannerModel scanner;
  NoiseModel noise;
  Trajectory trajectory;
  std::optional<GeneratedRecord> generated;
};

// Throw sfc::range::InputError (file:line:column: message).
Scene load_scene(const std::filesystem::path& file);
Scene parse_scene(const std::string& yaml_text, const std::filesystem::path& name_for_messages);
// The scene as a scene file (17 significant digits: loading it back gives the same numbers).
std::string to_yaml(const Scene& scene);

}  // namespace sfc::sim
