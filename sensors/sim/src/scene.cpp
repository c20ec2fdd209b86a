#include "sfc/sim/scene.hpp"

#include <sfc/range/input_error.hpp>
#include <sfc/range/yaml_reader.hpp>

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <set>

namespace sfc::sim {

namespace {
constexpr std::array<const char*, 14> kPartClassNames = {
    "unknown", "sheet", "pipe", "bent_pipe", "can", "muffler", "tank", "box",
    "rail", "axle", "differential", "suspension", "wheel", "foreign_object"};
}  // namespace

const char* to_string(PartClass part_class) { return kPartClassNames.at(static_cast<std::size_t>(part_class)); }

std::optional<PartClass> part_class_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kPartClassNames.size(); ++i)
    if (name == kPartClassNames[i]) return static_cast<PartClass>(i);
  return std::nullopt;
}

const std::vector<std::string>& part_class_names() {
  static const std::vector<std::string> names(kPartClassNames.begin(), kPartClassNames.end());
  return names;
}

namespace {

using range::Bounds;
using range::YamlReader;

constexpr double kDeg = std::numbers::pi / 180.0;

superquadric::Parameters parse_superquadric(const YamlReader& doc, const YAML::Node& node) {
  doc.expect_map(node, "superquadric");
  doc.expect_keys(node, {"size", "epsilon1", "epsilon2", "rotation_deg", "translation", "taper_x", "taper_y",
                         "bend_curvature", "bend_angle_deg"});
  superquadric::Parameters p;
  p.size = doc.vector3(node, "size", std::nullopt, {1e-4, 100});
  p.epsilon1 = doc.number(node, "epsilon1", 1.0, {superquadric::kMinEpsilon, superquadric::kMaxEpsilon});
  p.epsilon2 = doc.number(node, "epsilon2", 1.0, {superquadric::kMinEpsilon, superquadric::kMaxEpsilon});
  p.rotation = doc.vector3(node, "rotation_deg", Eigen::Vector3d::Zero(), {-720, 720}) * kDeg;
  p.translation = doc.vector3(node, "translation", std::nullopt, {-1e4, 1e4});
  p.taper_x = doc.number(node, "taper_x", 0.0, {-1, 1});
  p.taper_y = doc.number(node, "taper_y", 0.0, {-1, 1});
  // Bending about z folds the part onto itself once the radius is under its x/y extent.
  const double max_k = 1.0 / std::max(p.size.x(), p.size.y());
  p.bend_curvature = doc.number(node, "bend_curvature", 0.0, {0, max_k});
  p.bend_angle = doc.number(node, "bend_angle_deg", 0.0, {-360, 360}) * kDeg;
  return p;
}

Plane parse_plane(const YamlReader& doc, const YAML::Node& node) {
  doc.expect_map(node, "plane");
  doc.expect_keys(node, {"center", "normal", "axis", "size"});
  Plane p;
  p.center = doc.vector3(node, "center", std::nullopt, {-1e4, 1e4});
  p.normal = doc.vector3(node, "normal", Eigen::Vector3d(0, 0, 1), {-1e4, 1e4});
  if (p.normal.norm() < 1e-9) doc.fail(node["normal"], "normal = [0, 0, 0]. Violated constraint: |normal| > 0");
  p.normal.normalize();
  p.axis = doc.vector3(node, "axis", Eigen::Vector3d(1, 0, 0), {-1e4, 1e4});
  const Eigen::Vector3d in_plane = p.axis - p.axis.dot(p.normal) * p.normal;
  if (in_plane.norm() < 1e-6 * std::max(1.0, p.axis.norm()))
    doc.fail(node["axis"].IsDefined() ? node["axis"] : node,
             "axis is parallel to the normal. Violated constraint: axis not parallel to normal (give 'axis')");
  p.axis = in_plane.normalized();
  const auto size = doc.numbers(node, "size", 2, std::nullopt, {1e-6, 1e4});
  p.size = {size[0], size[1]};
  return p;
}

Part parse_part(const YamlReader& doc, const YAML::Node& node, std::size_t index) {
  const std::string where = "parts[" + std::to_string(index) + "]";
  doc.expect_map(node, where);
  doc.expect_keys(node, {"id", "name", "class", "superquadric", "plane", "specular"});
  Part part;
  part.id = static_cast<std::uint16_t>(doc.integer(node, "id", std::nullopt, {1, 65535}));
  part.name = doc.text(node, "name", "part-" + std::to_string(part.id));
  const bool has_sq = node["superquadric"].IsDefined(), has_plane = node["plane"].IsDefined();
  if (has_sq == has_plane)
    doc.fail(node, where + " ('" + part.name + "') must have exactly one of 'superquadric' or 'plane', found " +
                       (has_sq ? "both" : "neither"));
  if (has_sq) {
    part.kind = Part::Kind::superquadric;
    part.superquadric = parse_superquadric(doc, node["superquadric"]);
  } else {
    part.kind = Part::Kind::plane;
    part.plane = parse_plane(doc, node["plane"]);
  }
  part.specular = doc.number(node, "specular", 0.0, {0, 1});
  if (node["class"].IsDefined()) {
    const std::string name = doc.text(node, "class", std::nullopt);
    const auto parsed = part_class_from_string(name);
    if (!parsed) {
      std::string valid;
      for (const std::string& n : part_class_names()) valid += (valid.empty() ? "" : ", ") + n;
      const std::string near = range::nearest_name(name, part_class_names());
      doc.fail(node["class"], "class = " + name + " is not a part class." +
                                  (near.empty() ? "" : " Did you mean '" + near + "'?") + " Valid classes: " + valid);
    }
    part.part_class = *parsed;
  } else {
    part.part_class = part.kind == Part::Kind::plane ? PartClass::sheet : PartClass::unknown;
  }
  return part;
}

ScannerModel parse_scanner(const YamlReader& doc, const YAML::Node& node) {
  ScannerModel s;
  if (!node.IsDefined()) return s;
  doc.expect_map(node, "scanner");
  doc.expect_keys(node, {"columns", "bins", "codes_per_bin", "field_of_view_deg", "baseline", "range_near",
                         "range_far", "profile_rate"});
  s.columns = static_cast<int>(doc.integer(node, "columns", s.columns, {1, 8192}));
  s.bins = static_cast<int>(doc.integer(node, "bins", s.bins, {2, 4096}));
  s.codes_per_bin = static_cast<int>(doc.integer(node, "codes_per_bin", s.codes_per_bin, {1, 256}));
  if (static_cast<long long>(s.bins - 1) * s.codes_per_bin > 65534)
    doc.fail(node, "bins * codes_per_bin too large. Violated constraint: (bins - 1) * codes_per_bin <= 65534");
  s.field_of_view_deg = doc.number(node, "field_of_view_deg", s.field_of_view_deg, {1, 170});
  s.baseline = doc.number(node, "baseline", s.baseline, {1e-3, 10});
  s.range_near = doc.number(node, "range_near", s.range_near, {1e-3, 100});
  s.range_far = doc.number(node, "range_far", s.range_far, {s.range_near + 1e-3, 100});
  s.profile_rate = doc.number(node, "profile_rate", s.profile_rate, {1, 1e6});
  return s;
}

NoiseModel parse_noise(const YamlReader& doc, const YAML::Node& node) {
  NoiseModel n;
  if (!node.IsDefined()) return n;
  doc.expect_map(node, "noise");
  doc.expect_keys(node, {"range_sigma", "dropout", "grazing_limit_deg", "inter_reflections"});
  n.range_sigma = doc.number(node, "range_sigma", n.range_sigma, {0, 1});
  n.dropout = doc.number(node, "dropout", n.dropout, {0, 1});
  n.grazing_limit_deg = doc.number(node, "grazing_limit_deg", n.grazing_limit_deg, {0, 90});
  if (const YAML::Node r = node["inter_reflections"]; r.IsDefined()) {
    if (!r.IsScalar() || (r.Scalar() != "true" && r.Scalar() != "false"))
      doc.fail(r, "inter_reflections = " + (r.IsScalar() ? r.Scalar() : std::string("a non-scalar")) +
                      ". Valid values: true, false");
    n.inter_reflections = r.Scalar() == "true";
  }
  return n;
}

Trajectory parse_trajectory(const YamlReader& doc, const YAML::Node& node) {
  Trajectory t;
  if (!node.IsDefined()) return t;
  doc.expect_map(node, "trajectory");
  doc.expect_keys(node, {"speed", "sensor_height", "start", "heading_deg", "length", "passes", "bumps"});
  t.speed = doc.number(node, "speed", t.speed, {1e-4, 100});
  t.sensor_height = doc.number(node, "sensor_height", t.sensor_height, {-100, 100});
  const auto start = doc.numbers(node, "start", 2, std::vector<double>{0, 0}, {-1e4, 1e4});
  t.start = {start[0], start[1]};
  t.heading_deg = doc.number(node, "heading_deg", t.heading_deg, {-360, 360});
  t.length = doc.number(node, "length", t.length, {1e-4, 1e4});
  if (const YAML::Node passes = node["passes"]; passes.IsDefined()) {
    doc.expect_sequence(passes, "passes");
    if (passes.size() == 0) doc.fail(passes, "passes is empty. Violated constraint: at least one pass");
    t.passes.clear();
    for (std::size_t i = 0; i < passes.size(); ++i) {
      const YAML::Node p = passes[i];
      doc.expect_map(p, "passes[" + std::to_string(i) + "]");
      doc.expect_keys(p, {"lateral_offset", "heading_deg", "speed"});
      PassPlan plan{doc.number(p, "lateral_offset", 0.0, {-1e3, 1e3}), doc.number(p, "heading_deg", 0.0, {-90, 90}), {}};
      if (p["speed"].IsDefined()) plan.speed = doc.number(p, "speed", std::nullopt, {1e-4, 100});
      t.passes.push_back(plan);
    }
  }
  if (const YAML::Node bumps = node["bumps"]; bumps.IsDefined()) {
    doc.expect_sequence(bumps, "bumps");
    for (std::size_t i = 0; i < bumps.size(); ++i) {
      const YAML::Node b = bumps[i];
      doc.expect_map(b, "bumps[" + std::to_string(i) + "]");
      doc.expect_keys(b, {"at", "length", "height", "pitch_deg", "roll_deg"});
      Bump bump;
      bump.at = doc.number(b, "at", std::nullopt, {-1e4, 1e4});
      bump.length = doc.number(b, "length", bump.length, {1e-4, 1e3});
      bump.height = doc.number(b, "height", 0.0, {-1, 1});
      bump.pitch_deg = doc.number(b, "pitch_deg", 0.0, {-45, 45});
      bump.roll_deg = doc.number(b, "roll_deg", 0.0, {-45, 45});
      t.bumps.push_back(bump);
    }
  }
  return t;
}

std::vector<std::string> string_list(const YamlReader& doc, const YAML::Node& map, const std::string& key) {
  std::vector<std::string> out;
  const YAML::Node node = map[key];
  if (!node.IsDefined()) return out;
  doc.expect_sequence(node, key);
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar()) doc.fail(node[i], key + "[" + std::to_string(i) + "] must be a string");
    out.push_back(node[i].Scalar());
  }
  return out;
}

std::optional<GeneratedRecord> parse_generated(const YamlReader& doc, const YAML::Node& node) {
  if (!node.IsDefined()) return std::nullopt;
  doc.expect_map(node, "generated");
  doc.expect_keys(node, {"vehicle", "seed", "parking", "removed", "foreign_object"});
  GeneratedRecord g;
  g.vehicle = doc.text(node, "vehicle", std::nullopt);
  if (const YAML::Node seed = node["seed"]; seed.IsDefined()) {
    // Every 64-bit seed, which a double (YamlReader::integer) cannot hold exactly.
    const std::string text = seed.IsScalar() ? seed.Scalar() : std::string();
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), g.seed);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
      doc.fail(seed, "seed = " + (text.empty() ? std::string("a non-scalar") : text) +
                         ". Violated constraint: seed is an integer in [0, 2^64)");
  }
  if (const YAML::Node parking = node["parking"]; parking.IsDefined()) {
    doc.expect_map(parking, "parking");
    doc.expect_keys(parking, {"offset", "yaw_deg", "about"});
    const auto offset = doc.numbers(parking, "offset", 2, std::vector<double>{0, 0}, {-1e3, 1e3});
    g.parking_offset = {offset[0], offset[1]};
    g.parking_yaw_deg = doc.number(parking, "yaw_deg", 0.0, {-180, 180});
    const auto about = doc.numbers(parking, "about", 2, std::vector<double>{0, 0}, {-1e4, 1e4});
    g.parking_about = {about[0], about[1]};
  }
  g.removed = string_list(doc, node, "removed");
  if (const YAML::Node object = node["foreign_object"]; object.IsDefined()) {
    doc.expect_map(object, "foreign_object");
    doc.expect_keys(object, {"id", "shape", "size_class", "zone", "volume_l"});
    GeneratedRecord::ForeignObject o;
    o.id = static_cast<std::uint16_t>(doc.integer(object, "id", std::nullopt, {1, 65535}));
    o.shape = doc.text(object, "shape", std::nullopt);
    o.size_class = doc.text(object, "size_class", std::nullopt);
    o.zone = doc.text(object, "zone", std::nullopt);
    o.volume_l = doc.number(object, "volume_l", std::nullopt, {0, 1e6});
    g.foreign_object = o;
  }
  return g;
}

Scene parse(const YamlReader& doc) {
  const YAML::Node& root = doc.root();
  doc.expect_map(root, "a scene file");
  doc.expect_keys(root, {"scene", "scanner", "noise", "trajectory", "parts", "generated"});
  Scene scene;
  scene.name = doc.text(root, "scene", std::nullopt);
  scene.scanner = parse_scanner(doc, root["scanner"]);
  scene.noise = parse_noise(doc, root["noise"]);
  scene.trajectory = parse_trajectory(doc, root["trajectory"]);
  const YAML::Node parts = doc.required(root, "parts");
  doc.expect_sequence(parts, "parts");
  std::set<std::uint16_t> ids;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    Part part = parse_part(doc, parts[i], i);
    if (!ids.insert(part.id).second)
      doc.fail(parts[i]["id"], "id = " + std::to_string(part.id) + " is used by an earlier part. Violated constraint: part ids are unique");
    scene.parts.push_back(std::move(part));
  }
  scene.generated = parse_generated(doc, root["generated"]);
  if (scene.generated && scene.generated->foreign_object && !ids.count(scene.generated->foreign_object->id))
    doc.fail(root["generated"]["foreign_object"]["id"],
             "id = " + std::to_string(scene.generated->foreign_object->id) +
                 " names no part. Violated constraint: generated.foreign_object.id is the id of a part");
  return scene;
}

void emit_vector(YAML::Emitter& out, const char* key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

}  // namespace

Scene load_scene(const std::filesystem::path& file) { return parse(YamlReader(file)); }

Scene parse_scene(const std::string& yaml_text, const std::filesystem::path& name) {
  return parse(YamlReader(name, yaml_text));
}

std::string to_yaml(const Scene& scene) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "scene" << YAML::Value << scene.name;
  const ScannerModel& s = scene.scanner;
  out << YAML::Key << "scanner" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "columns" << YAML::Value << s.columns << YAML::Key << "bins" << YAML::Value << s.bins;
  out << YAML::Key << "codes_per_bin" << YAML::Value << s.codes_per_bin;
  out << YAML::Key << "field_of_view_deg" << YAML::Value << s.field_of_view_deg;
  out << YAML::Key << "baseline" << YAML::Value << s.baseline;
  out << YAML::Key << "range_near" << YAML::Value << s.range_near;
  out << YAML::Key << "range_far" << YAML::Value << s.range_far;
  out << YAML::Key << "profile_rate" << YAML::Value << s.profile_rate << YAML::EndMap;
  const NoiseModel& n = scene.noise;
  out << YAML::Key << "noise" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "range_sigma" << YAML::Value << n.range_sigma;
  out << YAML::Key << "dropout" << YAML::Value << n.dropout;
  out << YAML::Key << "grazing_limit_deg" << YAML::Value << n.grazing_limit_deg;
  out << YAML::Key << "inter_reflections" << YAML::Value << n.inter_reflections << YAML::EndMap;
  const Trajectory& t = scene.trajectory;
  out << YAML::Key << "trajectory" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "speed" << YAML::Value << t.speed;
  out << YAML::Key << "sensor_height" << YAML::Value << t.sensor_height;
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.start.x() << t.start.y() << YAML::EndSeq;
  out << YAML::Key << "heading_deg" << YAML::Value << t.heading_deg;
  out << YAML::Key << "length" << YAML::Value << t.length;
  out << YAML::Key << "passes" << YAML::Value << YAML::BeginSeq;
  for (const PassPlan& p : t.passes) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "lateral_offset" << YAML::Value << p.lateral_offset
        << YAML::Key << "heading_deg" << YAML::Value << p.heading_deg;
    if (p.speed) out << YAML::Key << "speed" << YAML::Value << *p.speed;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!t.bumps.empty()) {
    out << YAML::Key << "bumps" << YAML::Value << YAML::BeginSeq;
    for (const Bump& b : t.bumps)
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "at" << YAML::Value << b.at << YAML::Key << "length"
          << YAML::Value << b.length << YAML::Key << "height" << YAML::Value << b.height << YAML::Key << "pitch_deg"
          << YAML::Value << b.pitch_deg << YAML::Key << "roll_deg" << YAML::Value << b.roll_deg << YAML::EndMap;
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  out << YAML::Key << "parts" << YAML::Value << YAML::BeginSeq;
  for (const Part& part : scene.parts) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << part.id;
    out << YAML::Key << "name" << YAML::Value << part.name;
    out << YAML::Key << "class" << YAML::Value << to_string(part.part_class);
    if (part.kind == Part::Kind::superquadric) {
      const superquadric::Parameters& p = part.superquadric;
      out << YAML::Key << "superquadric" << YAML::Value << YAML::BeginMap;
      emit_vector(out, "size", p.size);
      out << YAML::Key << "epsilon1" << YAML::Value << p.epsilon1;
      out << YAML::Key << "epsilon2" << YAML::Value << p.epsilon2;
      emit_vector(out, "rotation_deg", p.rotation / kDeg);
      emit_vector(out, "translation", p.translation);
      out << YAML::Key << "taper_x" << YAML::Value << p.taper_x;
      out << YAML::Key << "taper_y" << YAML::Value << p.taper_y;
      out << YAML::Key << "bend_curvature" << YAML::Value << p.bend_curvature;
      out << YAML::Key << "bend_angle_deg" << YAML::Value << p.bend_angle / kDeg;
      out << YAML::EndMap;
    } else {
      out << YAML::Key << "plane" << YAML::Value << YAML::BeginMap;
      emit_vector(out, "center", part.plane.center);
      emit_vector(out, "normal", part.plane.normal);
      emit_vector(out, "axis", part.plane.axis);
      out << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << part.plane.size.x()
          << part.plane.size.y() << YAML::EndSeq;
      out << YAML::EndMap;
    }
    out << YAML::Key << "specular" << YAML::Value << part.specular;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (const auto& g = scene.generated) {
    out << YAML::Key << "generated" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "vehicle" << YAML::Value << g->vehicle;
    out << YAML::Key << "seed" << YAML::Value << g->seed;
    out << YAML::Key << "parking" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "offset" << YAML::Value << YAML::Flow << YAML::BeginSeq << g->parking_offset.x()
        << g->parking_offset.y() << YAML::EndSeq;
    out << YAML::Key << "yaw_deg" << YAML::Value << g->parking_yaw_deg;
    out << YAML::Key << "about" << YAML::Value << YAML::Flow << YAML::BeginSeq << g->parking_about.x()
        << g->parking_about.y() << YAML::EndSeq << YAML::EndMap;
    if (!g->removed.empty()) {
      out << YAML::Key << "removed" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const std::string& name : g->removed) out << name;
      out << YAML::EndSeq;
    }
    if (const auto& o = g->foreign_object) {
      out << YAML::Key << "foreign_object" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "id" << YAML::Value << o->id << YAML::Key << "shape" << YAML::Value << o->shape;
      out << YAML::Key << "size_class" << YAML::Value << o->size_class << YAML::Key << "zone" << YAML::Value
          << o->zone << YAML::Key << "volume_l" << YAML::Value << o->volume_l << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string("# SFC scene file (docs/simulator.md)\n") + out.c_str() + "\n";
}

}  // namespace sfc::sim
