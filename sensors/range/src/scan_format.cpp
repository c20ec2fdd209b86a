#include "sfc/range/scan_format.hpp"

#include "sfc/range/binary_file.hpp"
#include "sfc/range/input_error.hpp"
#include "sfc/range/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cassert>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace sfc::range {
namespace {

BinaryArray poses_array(const std::vector<Eigen::Isometry3d>& poses) {
  BinaryArray a;
  a.kind = ArrayKind::poses;
  a.type = ElementType::f64;
  a.dims = {7, static_cast<std::uint32_t>(poses.size()), 1};
  a.payload.resize(poses.size() * 7 * 8);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Quaterniond q(poses[i].linear());
    const double v[7] = {poses[i].translation().x(), poses[i].translation().y(), poses[i].translation().z(),
                         q.x(), q.y(), q.z(), q.w()};
    std::memcpy(a.payload.data() + i * 56, v, 56);
  }
  return a;
}

std::vector<Eigen::Isometry3d> read_poses(const std::filesystem::path& file) {
  const BinaryArray a = read_binary_array(file, ArrayKind::poses);
  if (a.type != ElementType::f64 || a.dims[0] != 7 || a.dims[2] != 1)
    throw InputError(file, 0, 0, "poses must be 7 x N x 1 float64 (tx ty tz qx qy qz qw)");
  std::vector<Eigen::Isometry3d> poses(a.dims[1]);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    double v[7];
    std::memcpy(v, a.payload.data() + i * 56, 56);
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    if (std::abs(q.norm() - 1.0) > 1e-6)
      throw InputError(file, 0, 0, "pose " + std::to_string(i) + " has a quaternion of norm " + std::to_string(q.norm()) +
                                       "; rotations must be unit quaternions");
    poses[i] = Eigen::Isometry3d::Identity();
    poses[i].linear() = q.toRotationMatrix();
    poses[i].translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  return poses;
}

template <typename T>
BinaryArray grid_array(ArrayKind kind, ElementType type, std::size_t width, std::size_t height,
                       const std::vector<T>& values, std::uint32_t aux = 0) {
  BinaryArray a;
  a.kind = kind;
  a.type = type;
  a.dims = {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height), 1};
  a.aux = aux;
  a.payload.resize(values.size() * sizeof(T));
  std::memcpy(a.payload.data(), values.data(), a.payload.size());
  return a;
}

template <typename T>
std::vector<T> read_grid(const std::filesystem::path& file, ArrayKind kind, ElementType type,
                         std::size_t width, std::size_t height) {
  const BinaryArray a = read_binary_array(file, kind);
  if (a.type != type || a.dims[0] != width || a.dims[1] != height || a.dims[2] != 1)
    throw InputError(file, 0, 0, to_string(kind) + " is " + std::to_string(a.dims[0]) + " x " +
                                     std::to_string(a.dims[1]) + " x " + std::to_string(a.dims[2]) +
                                     "; the pass's range image is " + std::to_string(width) + " x " +
                                     std::to_string(height) + " x 1");
  std::vector<T> values(a.payload.size() / sizeof(T));
  std::memcpy(values.data(), a.payload.data(), a.payload.size());
  return values;
}

}  // namespace

const char* to_string(PixelStatus status) {
  switch (status) {
    case PixelStatus::measured: return "measured";
    case PixelStatus::no_surface: return "no_surface";
    case PixelStatus::camera_occluded: return "camera_occluded";
    case PixelStatus::dropout: return "dropout";
    case PixelStatus::grazing: return "grazing";
    case PixelStatus::inter_reflection: return "inter_reflection";
  }
  return "unknown";
}

void write_scan(const std::filesystem::path& dir, const Scan& scan, const std::string& ground_truth_yaml) {
  std::filesystem::create_directories(dir);
  save_calibration_file(dir / "calibration.yaml", scan.calibration);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "sfc_scan" << YAML::Value << kScanFormatVersion;
  out << YAML::Key << "scene" << YAML::Value << scan.scene;
  out << YAML::Key << "seed" << YAML::Value << scan.seed;
  out << YAML::Key << "profile_rate" << YAML::Value << scan.profile_rate;
  out << YAML::Key << "calibration" << YAML::Value << "calibration.yaml";
  if (!ground_truth_yaml.empty()) {
    std::ofstream gt(dir / "ground_truth.yaml", std::ios::trunc);
    gt << ground_truth_yaml;
    if (!gt) throw std::runtime_error((dir / "ground_truth.yaml").string() + ": cannot write the file");
    out << YAML::Key << "ground_truth" << YAML::Value << "ground_truth.yaml";
  }
  out << YAML::Key << "passes" << YAML::Value << YAML::BeginSeq;
  for (const ScanPass& pass : scan.passes) {
    assert(pass.poses.size() == pass.range.profiles());
    std::filesystem::create_directories(dir / pass.name);
    const std::string prefix = pass.name + "/";
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << pass.name;
    out << YAML::Key << "lateral_offset" << YAML::Value << pass.lateral_offset;
    out << YAML::Key << "heading_deg" << YAML::Value << pass.heading_deg;
    out << YAML::Key << "columns" << YAML::Value << pass.range.width();
    out << YAML::Key << "profiles" << YAML::Value << pass.range.profiles();
    write_binary_array(dir / (prefix + "range.sfcb"),
                       grid_array(ArrayKind::range_image, ElementType::u16, pass.range.width(), pass.range.profiles(),
                                  pass.range.codes(), pass.range.no_measurement()));
    out << YAML::Key << "range" << YAML::Value << prefix + "range.sfcb";
    write_binary_array(dir / (prefix + "poses.sfcb"), poses_array(pass.poses));
    out << YAML::Key << "poses" << YAML::Value << prefix + "poses.sfcb";
    if (!pass.nominal_poses.empty()) {
      write_binary_array(dir / (prefix + "nominal_poses.sfcb"), poses_array(pass.nominal_poses));
      out << YAML::Key << "nominal_poses" << YAML::Value << prefix + "nominal_poses.sfcb";
    }
    if (!pass.part_ids.empty()) {
      write_binary_array(dir / (prefix + "part_ids.sfcb"),
                         grid_array(ArrayKind::part_ids, ElementType::u16, pass.range.width(), pass.range.profiles(),
                                    pass.part_ids));
      out << YAML::Key << "part_ids" << YAML::Value << prefix + "part_ids.sfcb";
    }
    if (!pass.pixel_status.empty()) {
      write_binary_array(dir / (prefix + "pixel_status.sfcb"),
                         grid_array(ArrayKind::pixel_status, ElementType::u8, pass.range.width(), pass.range.profiles(),
                                    pass.pixel_status));
      out << YAML::Key << "pixel_status" << YAML::Value << prefix + "pixel_status.sfcb";
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  std::ofstream index(dir / "scan.yaml", std::ios::trunc);
  index << "# SFC scan directory (docs/scan-format.md)\n" << out.c_str() << "\n";
  if (!index) throw std::runtime_error((dir / "scan.yaml").string() + ": cannot write the file");
}

Scan read_scan(const std::filesystem::path& dir) {
  const std::filesystem::path index_file = dir / "scan.yaml";
  if (!std::filesystem::is_directory(dir)) throw InputError(dir, 0, 0, "not a scan directory (no such directory)");
  YamlReader doc(index_file);
  const YAML::Node& root = doc.root();
  doc.expect_map(root, "a scan index");
  doc.expect_keys(root, {"sfc_scan", "scene", "seed", "profile_rate", "calibration", "ground_truth", "passes"});
  const long long version = doc.integer(root, "sfc_scan", std::nullopt, {1, 1e9});
  if (version != kScanFormatVersion)
    doc.fail(root["sfc_scan"], "scan format version " + std::to_string(version) +
                                   " is not supported; this reader understands version " +
                                   std::to_string(kScanFormatVersion));
  Scan scan;
  scan.scene = doc.text(root, "scene", std::string{});
  scan.seed = static_cast<std::uint64_t>(doc.number(root, "seed", 0.0, {0, 1.8446744073709552e19}));
  if (root["seed"].IsDefined()) {
    // Seeds use all 64 bits, beyond a double's 53: read the digits themselves.
    try {
      scan.seed = root["seed"].as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      doc.fail(root["seed"], "seed = " + root["seed"].Scalar() +
                                 ". Violated constraint: seed is a whole number 0..18446744073709551615 written in digits");
    }
  }
  scan.profile_rate = doc.number(root, "profile_rate", 500.0, {1e-3, 1e7});
  scan.calibration = load_calibration_file(dir / doc.text(root, "calibration", std::nullopt));
  if (root["ground_truth"].IsDefined()) {
    const std::filesystem::path gt = dir / doc.text(root, "ground_truth", std::nullopt);
    if (!std::filesystem::exists(gt)) doc.fail(root["ground_truth"], "ground truth file " + gt.string() + " does not exist");
    scan.ground_truth = std::filesystem::absolute(gt);
  }
  const YAML::Node passes = doc.required(root, "passes");
  doc.expect_sequence(passes, "passes");
  for (std::size_t k = 0; k < passes.size(); ++k) {
    const YAML::Node p = passes[k];
    doc.expect_map(p, "passes[" + std::to_string(k) + "]");
    doc.expect_keys(p, {"name", "lateral_offset", "heading_deg", "columns", "profiles", "range", "poses",
                        "nominal_poses", "part_ids", "pixel_status"});
    ScanPass pass;
    pass.name = doc.text(p, "name", "pass-" + std::to_string(k));
    pass.lateral_offset = doc.number(p, "lateral_offset", 0.0);
    pass.heading_deg = doc.number(p, "heading_deg", 0.0);
    const std::filesystem::path range_file = dir / doc.text(p, "range", std::nullopt);
    const BinaryArray r = read_binary_array(range_file, ArrayKind::range_image);
    if (r.type != ElementType::u16 || r.dims[2] != 1)
      throw InputError(range_file, 0, 0, "range image must be columns x profiles x 1 uint16");
    pass.range = RangeImage(r.dims[0], r.dims[1], static_cast<std::uint16_t>(r.aux));
    std::memcpy(pass.range.codes().data(), r.payload.data(), r.payload.size());
    if (p["columns"].IsDefined() && doc.integer(p, "columns", std::nullopt) != static_cast<long long>(r.dims[0]))
      doc.fail(p["columns"], "columns = " + p["columns"].Scalar() + " but " + range_file.string() + " has " +
                                 std::to_string(r.dims[0]));
    if (p["profiles"].IsDefined() && doc.integer(p, "profiles", std::nullopt) != static_cast<long long>(r.dims[1]))
      doc.fail(p["profiles"], "profiles = " + p["profiles"].Scalar() + " but " + range_file.string() + " has " +
                                  std::to_string(r.dims[1]));
    if (pass.range.width() != static_cast<std::size_t>(scan.calibration.calibration.columns()))
      throw InputError(range_file, 0, 0, "range image is " + std::to_string(pass.range.width()) +
                                             " columns wide; the calibration is for " +
                                             std::to_string(scan.calibration.calibration.columns()));
    const std::filesystem::path poses_file = dir / doc.text(p, "poses", std::nullopt);
    pass.poses = read_poses(poses_file);
    if (pass.poses.size() != pass.range.profiles())
      throw InputError(poses_file, 0, 0, std::to_string(pass.poses.size()) + " poses for a range image of " +
                                             std::to_string(pass.range.profiles()) + " profiles");
    if (p["nominal_poses"].IsDefined()) {
      const std::filesystem::path f = dir / doc.text(p, "nominal_poses", std::nullopt);
      pass.nominal_poses = read_poses(f);
      if (pass.nominal_poses.size() != pass.range.profiles())
        throw InputError(f, 0, 0, std::to_string(pass.nominal_poses.size()) + " poses for a range image of " +
                                      std::to_string(pass.range.profiles()) + " profiles");
    }
    if (p["part_ids"].IsDefined())
      pass.part_ids = read_grid<std::uint16_t>(dir / doc.text(p, "part_ids", std::nullopt), ArrayKind::part_ids,
                                               ElementType::u16, pass.range.width(), pass.range.profiles());
    if (p["pixel_status"].IsDefined()) {
      const std::filesystem::path f = dir / doc.text(p, "pixel_status", std::nullopt);
      pass.pixel_status = read_grid<std::uint8_t>(f, ArrayKind::pixel_status, ElementType::u8, pass.range.width(),
                                                  pass.range.profiles());
      for (std::size_t i = 0; i < pass.pixel_status.size(); ++i)
        if (pass.pixel_status[i] > static_cast<std::uint8_t>(PixelStatus::inter_reflection))
          throw InputError(f, 0, 0, "pixel " + std::to_string(i) + " has status " +
                                        std::to_string(pass.pixel_status[i]) + " (valid: 0 to 5)");
    }
    scan.passes.push_back(std::move(pass));
  }
  return scan;
}

}  // namespace sfc::range
