#include "sfc/sim/scene.hpp"

#include <sfc/range/input_error.hpp>
#include <sfc/range/yaml_reader.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <set>

namespace sfc::sim {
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
  doc.expect_keys(node, {"id", "name", "superquadric", "plane", "specular"});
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
      doc.expect_keys(p, {"lateral_offset", "heading_deg"});
      t.passes.push_back({doc.number(p, "lateral_offset", 0.0, {-1e3, 1e3}), doc.number(p, "heading_deg", 0.0, {-90, 90})});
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

Scene parse(const YamlReader& doc) {
  const YAML::Node& root = doc.root();
  doc.expect_map(root, "a scene file");
  doc.expect_keys(root, {"scene", "scanner", "noise", "trajectory", "parts"});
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
  for (const PassPlan& p : t.passes)
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "lateral_offset" << YAML::Value << p.lateral_offset
        << YAML::Key << "heading_deg" << YAML::Value << p.heading_deg << YAML::EndMap;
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
  out << YAML::EndSeq << YAML::EndMap;
  return std::string("# SFC scene file (docs/simulator.md)\n") + out.c_str() + "\n";
}

}  // namespace sfc::sim
