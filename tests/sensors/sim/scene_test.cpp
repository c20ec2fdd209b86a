#include <sfc/range/input_error.hpp>
#include <sfc/sim/scene.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace sfc::sim {
namespace {

const char* kMinimal = R"(scene: minimal
parts:
  - id: 1
    name: ball
    superquadric: {size: [0.1, 0.1, 0.1], translation: [0, 0, 0.4]}
)";

struct ErrorCase {
  std::string yaml;
  std::string message;
  int line;
  int column;
};

void expect_scene_error(const ErrorCase& c) {
  try {
    parse_scene(c.yaml, "bad.yaml");
    ADD_FAILURE() << "no error for:\n" << c.yaml;
  } catch (const range::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:", 0), 0u) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
  }
}

TEST(Scene, MinimalSceneGetsTheDocumentedDefaults) {
  const Scene scene = parse_scene(kMinimal, "minimal.yaml");
  EXPECT_EQ(scene.name, "minimal");
  ASSERT_EQ(scene.parts.size(), 1u);
  EXPECT_EQ(scene.parts[0].kind, Part::Kind::superquadric);
  EXPECT_EQ(scene.parts[0].superquadric.translation, Eigen::Vector3d(0, 0, 0.4));
  EXPECT_EQ(scene.scanner.columns, 512);
  EXPECT_EQ(scene.scanner.bins, 256);
  EXPECT_EQ(scene.scanner.profile_rate, 500);
  EXPECT_EQ(scene.trajectory.passes.size(), 1u);
}

TEST(Scene, BadScenesNameFileLineColumnAndWhatIsValid) {
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    superquadric: {size: [1, 1, 1], translation: [0, 0, 0], epsilon1: 3}\n",
                      "epsilon1 = 3. Violated constraint: 0.1 <= epsilon1 <= 1.9", 4, 71});
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    superquadirc: {size: [1, 1, 1]}\n",
                      "unknown key 'superquadirc'. Did you mean 'superquadric'?", 4, 5});
  expect_scene_error({"scene: x\nscaner: {columns: 4}\nparts: []\n", "unknown key 'scaner'. Did you mean 'scanner'?", 2, 1});
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    name: thing\n", "must have exactly one of 'superquadric' or 'plane', found neither", 3, 5});
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    plane: {center: [0, 0, 1], size: [1, 1]}\n  - id: 1\n    plane: {center: [0, 0, 1], size: [1, 1]}\n",
                      "id = 1 is used by an earlier part", 5, 9});
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    superquadric: {size: [1, 1], translation: [0, 0, 0]}\n",
                      "size must be a sequence of 3 numbers, found a sequence of 2", 4, 26});
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    superquadric: {size: [1, 1, one], translation: [0, 0, 0]}\n",
                      "size[2] must be a number, found 'one'", 4, 33});
  expect_scene_error({"scene: x\ntrajectory: {speed: 0.5, passes: []}\nparts: []\n", "passes is empty", 2, 34});
  expect_scene_error({"scene: x\nparts: [\n", "YAML syntax error", 3, 1});
  expect_scene_error({"parts: []\n", "missing required key 'scene'", 1, 1});
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    plane: {center: [0, 0, 1], normal: [0, 0, 1], axis: [0, 0, 2], size: [1, 1]}\n",
                      "axis is parallel to the normal", 4, 57});
  expect_scene_error({"scene: x\nnoise: {inter_reflections: maybe}\nparts: []\n", "inter_reflections = maybe. Valid values: true, false", 2, 28});
}

TEST(Scene, MissingFileIsNamed) {
  try {
    load_scene("/nonexistent/scene.yaml");
    ADD_FAILURE();
  } catch (const range::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.yaml: cannot open the file for reading");
  }
}

TEST(Scene, ToYamlRoundTripsEveryParameter) {
  const Scene scene = load_scene(std::filesystem::path(SFC_SCENES_DIR) / "sedan_exhaust.yaml");
  const Scene back = parse_scene(to_yaml(scene), "truth.yaml");
  ASSERT_EQ(back.parts.size(), scene.parts.size());
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const Part& a = scene.parts[i];
    const Part& b = back.parts[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.specular, b.specular);
    const auto pa = a.superquadric.to_array(), pb = b.superquadric.to_array();
    for (std::size_t k = 0; k < 15; ++k) EXPECT_NEAR(pa[k], pb[k], 1e-15) << a.name << " parameter " << k;
    EXPECT_EQ(a.plane.center, b.plane.center);
    EXPECT_EQ(a.plane.size, b.plane.size);
  }
  EXPECT_EQ(back.trajectory.passes.size(), scene.trajectory.passes.size());
  EXPECT_EQ(back.trajectory.bumps.size(), scene.trajectory.bumps.size());
  EXPECT_EQ(back.scanner.baseline, scene.scanner.baseline);
}

TEST(Scene, ShippedScenesLoadAndEveryPartHasAClass) {
  for (const char* name : {"sedan_exhaust.yaml", "axle_fuel_tank.yaml", "foreign_object.yaml",
                           "sedan_with_foreign_object.yaml", "sedan.yaml", "suv.yaml", "pickup.yaml", "van.yaml",
                           "small_truck.yaml"}) {
    const Scene scene = load_scene(std::filesystem::path(SFC_SCENES_DIR) / name);
    EXPECT_GE(scene.parts.size(), 4u) << name;
    EXPECT_GE(scene.trajectory.passes.size(), 2u) << name;
    EXPECT_FALSE(scene.trajectory.bumps.empty()) << name;
    for (const Part& part : scene.parts) EXPECT_NE(part.part_class, PartClass::unknown) << name << ": " << part.name;
  }
}

TEST(Scene, PartClassIsParsedDefaultedAndWrittenBack) {
  const Scene scene = parse_scene(R"(scene: classes
parts:
  - {id: 1, class: bent_pipe, superquadric: {size: [0.02, 0.02, 0.2], translation: [0, 0, 0.3]}}
  - {id: 2, superquadric: {size: [0.1, 0.1, 0.1], translation: [0, 0, 0.4]}}
  - {id: 3, plane: {center: [0, 0, 0.5], size: [1, 1]}}
  - {id: 4, class: foreign_object, plane: {center: [0, 0, 0.45], size: [0.1, 0.1]}}
)",
                                  "classes.yaml");
  ASSERT_EQ(scene.parts.size(), 4u);
  EXPECT_EQ(scene.parts[0].part_class, PartClass::bent_pipe);
  EXPECT_EQ(scene.parts[1].part_class, PartClass::unknown);  // no class: a superquadric is unknown ...
  EXPECT_EQ(scene.parts[2].part_class, PartClass::sheet);    // ... and a plane a sheet
  EXPECT_EQ(scene.parts[3].part_class, PartClass::foreign_object);
  const Scene back = parse_scene(to_yaml(scene), "back.yaml");
  for (std::size_t i = 0; i < scene.parts.size(); ++i) EXPECT_EQ(back.parts[i].part_class, scene.parts[i].part_class);
  // Names and the enum agree both ways, for every class.
  ASSERT_EQ(part_class_names().size(), 14u);
  for (const std::string& name : part_class_names()) EXPECT_EQ(to_string(*part_class_from_string(name)), name);
  EXPECT_FALSE(part_class_from_string("pipes"));
}

TEST(Scene, UnknownClassNamesTheNearestAndEveryValidClass) {
  expect_scene_error({"scene: x\nparts:\n  - id: 1\n    class: mufler\n    plane: {center: [0, 0, 1], size: [1, 1]}\n",
                      "class = mufler is not a part class. Did you mean 'muffler'? Valid classes: unknown, sheet, pipe, "
                      "bent_pipe, can, muffler, tank, box, rail, axle, differential, suspension, wheel, foreign_object",
                      4, 12});
}

TEST(Scene, PassSpeedAndTheGeneratorsRecordRoundTrip) {
  const Scene scene = parse_scene(R"(scene: generated
trajectory:
  passes: [{lateral_offset: 0.1, heading_deg: 2, speed: 0.35}, {lateral_offset: -0.1}]
parts:
  - {id: 1, plane: {center: [0, 0, 0.5], size: [1, 1]}}
  - {id: 9, name: foreign_ball, class: foreign_object, superquadric: {size: [0.03, 0.03, 0.03], translation: [0, 0, 0.4]}}
generated:
  vehicle: sedan
  seed: 18446744073709551615
  parking: {offset: [0.1, -0.2], yaw_deg: 7.5, about: [2.4, 0]}
  removed: [muffler, heat_shield]
  foreign_object: {id: 9, shape: ball, size_class: xs, zone: floor, volume_l: 0.1}
)",
                                  "generated.yaml");
  ASSERT_EQ(scene.trajectory.passes.size(), 2u);
  EXPECT_EQ(scene.trajectory.passes[0].speed, 0.35);
  EXPECT_FALSE(scene.trajectory.passes[1].speed);
  ASSERT_TRUE(scene.generated);
  EXPECT_EQ(scene.generated->seed, 18446744073709551615ull);  // every 64-bit seed, exactly
  const Scene back = parse_scene(to_yaml(scene), "back.yaml");
  EXPECT_EQ(back.trajectory.passes[0].speed, 0.35);
  EXPECT_FALSE(back.trajectory.passes[1].speed);
  ASSERT_TRUE(back.generated);
  const GeneratedRecord& g = *back.generated;
  EXPECT_EQ(g.vehicle, "sedan");
  EXPECT_EQ(g.seed, 18446744073709551615ull);
  EXPECT_EQ(g.parking_offset, Eigen::Vector2d(0.1, -0.2));
  EXPECT_EQ(g.parking_yaw_deg, 7.5);
  EXPECT_EQ(g.parking_about, Eigen::Vector2d(2.4, 0));
  EXPECT_EQ(g.removed, (std::vector<std::string>{"muffler", "heat_shield"}));
  ASSERT_TRUE(g.foreign_object);
  EXPECT_EQ(g.foreign_object->id, 9);
  EXPECT_EQ(g.foreign_object->shape, "ball");
  EXPECT_EQ(g.foreign_object->size_class, "xs");
  EXPECT_EQ(g.foreign_object->zone, "floor");
  EXPECT_EQ(g.foreign_object->volume_l, 0.1);
  EXPECT_FALSE(parse_scene(kMinimal, "minimal.yaml").generated);
}

TEST(Scene, BadSpeedSeedOrObjectIdIsRejected) {
  expect_scene_error({"scene: x\ntrajectory: {passes: [{speed: -1}]}\nparts: []\n",
                      "speed = -1. Violated constraint: 0.0001 <= speed <= 100", 2, 31});
  expect_scene_error({"scene: x\nparts: []\ngenerated: {vehicle: v, seed: -3}\n",
                      "seed = -3. Violated constraint: seed is an integer in [0, 2^64)", 3, 31});
  expect_scene_error({"scene: x\nparts:\n  - {id: 1, plane: {center: [0, 0, 1], size: [1, 1]}}\n"
                      "generated: {vehicle: v, foreign_object: {id: 2, shape: box, size_class: s, zone: floor, volume_l: 0.25}}\n",
                      "id = 2 names no part. Violated constraint: generated.foreign_object.id is the id of a part", 4, 46});
}

}  // namespace
}  // namespace sfc::sim
