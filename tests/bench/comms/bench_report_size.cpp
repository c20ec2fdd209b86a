// How small a superquadric report is against the mesh it replaces, and what Draco costs and saves
// when geometry has to travel too.
//   bench_comms_report_size [--vertices N]      (default 125000, the seed paper's mesh)
//   bench_comms_report_size --brick build/bin/sfc-brick [--scene SCENE.yaml] [--seed S] [--vertices N] [--check]
// With --brick, also a real inspection: the brick (sim-scanner: every pass of the scene, as fast
// as it can; vehicle-model; dds-publisher) runs as a child process on a DDS domain of its own, and
// this process receives its reports and the model mesh's geometry blob as a station does, then
// prints each report's size (the parameters, the parts, the whole XCDR sample with and without the
// Draco points) against the integrated mesh it replaces (the seed paper's data reduction: its
// 125K-vertex mesh of 11 passes, 375K floats, against 4 parts' 60 floats, 6,250 x). --check makes
// it a test of the inspection's report: exit 1 unless the final report came after a provisional
// one per earlier pass, says so (inspection, passes, pass index, coverage, a planar patch with its
// seen fraction), carries the unexplained points, and its parameters are under 2 KB and reduce the
// integrated mesh more than the seed's figure.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>

#include "dds_test_environment.hpp"
#include "peer_process.hpp"
#include "report_codec.hpp"
#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/geometric_error.hpp"
#include "sfc/compress/parameter_quantization.hpp"
#include "sfc/dds/endpoint.hpp"
#include "sfc/idl/byte_encoding.hpp"
#include "superquadric_reports.hpp"
#include "temp_directory.hpp"

using namespace sfc;
using Clock = std::chrono::steady_clock;

namespace {

// An undercarriage-like height field over 2.0 x 1.5 m with ~n vertices, as a grid mesh.
compress::TriangleMesh undercarriage(std::size_t n) {
  const auto nx = static_cast<std::uint32_t>(std::ceil(std::sqrt(static_cast<double>(n) * 4.0 / 3.0)));
  const auto ny = static_cast<std::uint32_t>(std::ceil(static_cast<double>(n) / nx));
  compress::TriangleMesh mesh;
  for (std::uint32_t j = 0; j < ny; ++j) {
    for (std::uint32_t i = 0; i < nx; ++i) {
      const float x = 2.0F * static_cast<float>(i) / static_cast<float>(nx - 1);
      const float y = 1.5F * static_cast<float>(j) / static_cast<float>(ny - 1);
      const float pipe = 0.08F * std::exp(-50.0F * (y - 0.75F) * (y - 0.75F));
      mesh.vertices.push_back({x, y, 0.3F + pipe + 0.02F * std::sin(9.0F * x) * std::cos(7.0F * y)});
    }
  }
  for (std::uint32_t j = 0; j + 1 < ny; ++j) {
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i;
      mesh.faces.push_back({a, a + 1, a + nx});
      mesh.faces.push_back({a + 1, a + nx + 1, a + nx});
    }
  }
  return mesh;
}

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

constexpr double kSeedReduction = 375000.0 / 60.0;   // the seed paper: 125K vertices x 3 floats / 4 parts x 15 floats

// Bytes of the parameters proper: the quantization table and each part's 15 codes.
std::size_t parameter_bytes(std::size_t parts) { return 2 * 15 * 4 + parts * 15 * 2; }

// Failures of --check, printed and counted.
struct Checks {
  int failed = 0;
  void expect(bool ok, const std::string& what) {
    if (ok) return;
    std::printf("CHECK FAILED: %s\n", what.c_str());
    ++failed;
  }
};

// One inspection of `scene` through the brick; prints its reports. 0 when the final report came
// (and, with `check`, is what it should be).
int measure_inspection(const std::string& brick, const std::filesystem::path& configs, const std::filesystem::path& scene,
                       std::uint64_t seed, bool check) {
  using Report = idl::SuperquadricReport;
  test::TempDirectory dir("sfc-bench-report-size");
  const dds_domainid_t domain = test::unique_domain_id();
  const std::filesystem::path dds_config = configs / "dds" / "loopback.xml";
  const std::filesystem::path calibration = configs / "calibration" / "sim-ranger.yaml";
  {
    std::ofstream m(dir.path() / "brick.yaml");
    m << "brick: bench-report-size\nhealth_period: 1.0\nsupervision: {watchdog: 120}\nmodules:\n"
      << "  - {name: scanner, kind: sensor, plugin: sim-scanner, config: {scene: " << scene << ", calibration: "
      << calibration << ", seed: " << seed << ", passes: 0, loop: false, realtime: false, first_inspection_id: 1}}\n"
      << "  - {name: modeler, kind: fusion, plugin: vehicle-model, inputs: {images: {from: scanner.images, capacity: 8}},"
      << " config: {calibration: " << calibration << "}}\n"
      << "  - name: uplink\n    kind: comms\n    plugin: dds-publisher\n"
      << "    inputs: {reports: modeler.superquadrics, parts: modeler.model, geometry: modeler.model}\n"
      << "    config: {domain: " << domain << ", dds_config: " << dds_config << ", spool: {directory: "
      << dir.path() / "spool" << ", fsync: false},\n"
      << "             routes: {reports: {partitions: [bench], history: 0}, geometry: {partitions: [bench], history: 0}}}\n";
  }
  dds::Participant participant({.domain_id = domain, .config_file = dds_config.string()});
  dds::Topic<Report> report_topic(participant);
  dds::Topic<idl::GeometryBlob> blob_topic(participant);
  dds::Reader<Report> reports(participant, report_topic, {"bench"}, {.history_depth = 0});
  dds::Reader<idl::GeometryBlob> blobs(participant, blob_topic, {"bench"}, {.history_depth = 0});
  const std::string log = (dir.path() / "brick.log").string();
  const auto started = Clock::now();
  test::PeerProcess child({"/bin/sh", "-c", "exec \"$0\" run \"$1\" > \"$2\" 2>&1", brick,
                           (dir.path() / "brick.yaml").string(), log});
  std::vector<Report> got;
  std::map<std::uint64_t, idl::GeometryBlob> meshes;   // by scan_id: a model's mesh and its report share it
  bool final_seen = false;
  // Until the final report and its mesh are here, or the brick ended (a second more for what it sent last).
  std::optional<Clock::time_point> exited;
  while (!(final_seen && meshes.count(got.back().scan_id)) && (!exited || Clock::now() < *exited + std::chrono::seconds(1))) {
    if (!exited && !child.running()) exited = Clock::now();
    reports.wait(std::chrono::milliseconds(100));
    for (auto& s : reports.take()) {
      if (!s.value) {
        std::fprintf(stderr, "malformed report: %s\n", s.error.c_str());
        continue;
      }
      final_seen |= s.value->inspection.final_model;
      got.push_back(std::move(*s.value));
    }
    for (auto& s : blobs.take())
      if (s.value) meshes[s.value->scan_id] = std::move(*s.value);
  }
  const double seconds = ms_since(started) / 1000;
  const int status = child.exit_status();
  if (!final_seen || !meshes.count(got.back().scan_id)) {
    std::printf("no final report (and its mesh) within %.0f s; the brick exited %d, its log is %s\n", seconds, status,
                log.c_str());
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) std::printf("  %s\n", line.c_str());
    return 1;
  }
  std::printf("\ninspection of %s (seed %llu) through sfc-brick, received as a station receives it (%.0f s)\n",
              scene.filename().c_str(), static_cast<unsigned long long>(seed), seconds);
  {
    std::ifstream in(log);   // what the brick said about its models, and any warning
    for (std::string line; std::getline(in, line);)
      if (line.find("model of inspection") != std::string::npos || line.find("level=warn") != std::string::npos ||
          line.find("level=error") != std::string::npos)
        std::printf("  brick: %s\n", line.substr(line.find("msg=")).c_str());
  }
  for (const Report& r : got) {
    const auto mesh = meshes.find(r.scan_id);
    Report bare = r;
    bare.unexplained_point_count = 0;
    bare.unexplained_points_draco.clear();
    const std::size_t sample = dds::detail::encoded_report_size(r), without_points = dds::detail::encoded_report_size(bare);
    std::size_t patches = 0;
    for (const auto& p : r.parts) patches += p.primitive == idl::PartPrimitive::planar_patch;
    std::printf("  report #%llu %s after pass %u (%u passes): %zu parts (%zu planar patches), coverage %.1f %%, "
                "registration rms %.2f mm\n",
                static_cast<unsigned long long>(r.sequence_number), r.inspection.final_model ? "final" : "provisional",
                r.pass.pass_index, r.inspection.pass_count, r.parts.size(), patches, 100.0 * r.inspection.coverage,
                1000.0 * r.inspection.registration_rms_m);
    std::printf("    parameters (table + codes) %zu B; parts on the wire %zu B; sample without points %zu B; "
                "%u unexplained points %zu B Draco; whole sample %zu B\n",
                parameter_bytes(r.parts.size()), r.parts.size() * 72, without_points, r.unexplained_point_count,
                r.unexplained_points_draco.size(), sample);
    if (mesh == meshes.end()) continue;
    const double vertex_bytes = 12.0 * mesh->second.vertex_count, face_bytes = 12.0 * mesh->second.face_count;
    std::printf("    integrated mesh %u vertices (%.0f floats, %.0f B), %u triangles, %.0f B with them; Draco mesh %zu B\n",
                mesh->second.vertex_count, vertex_bytes / 4, vertex_bytes, mesh->second.face_count,
                vertex_bytes + face_bytes, mesh->second.draco.size());
    std::printf("    reduction: vertex floats / parameters %.0f x (the seed's %.0f x); mesh with triangles / sample "
                "without points %.0f x, / whole sample %.0f x\n",
                vertex_bytes / static_cast<double>(parameter_bytes(r.parts.size())), kSeedReduction,
                (vertex_bytes + face_bytes) / static_cast<double>(without_points),
                (vertex_bytes + face_bytes) / static_cast<double>(sample));
  }
  if (!check) return 0;
  Checks c;
  const Report& last = got.back();
  const auto& mesh = meshes.at(last.scan_id);
  c.expect(last.inspection.final_model, "the last report is the final model");
  c.expect(last.inspection.inspection_id == 1, "inspection id " + std::to_string(last.inspection.inspection_id) + " == 1");
  c.expect(last.inspection.pass_count >= 2 && last.pass.pass_index + 1 == last.inspection.pass_count,
           "pass index " + std::to_string(last.pass.pass_index) + " is the last of " +
               std::to_string(last.inspection.pass_count) + " (>= 2) passes");
  c.expect(got.size() == last.inspection.pass_count, std::to_string(got.size()) + " reports: one per pass");
  for (std::size_t k = 0; k + 1 < got.size(); ++k)
    c.expect(!got[k].inspection.final_model && got[k].pass.pass_index == k &&
                 got[k].inspection.inspection_id == last.inspection.inspection_id,
             "report " + std::to_string(k) + " is the provisional model after pass " + std::to_string(k));
  c.expect(last.inspection.coverage > 0.5F && last.inspection.seen_area_m2 > 0.0F, "coverage and seen area");
  c.expect(last.inspection.vehicle_frame == last.sensor_pose, "the vehicle frame is the frame's pose");
  c.expect(std::any_of(last.parts.begin(), last.parts.end(),
                       [](const idl::SuperquadricPart& p) {
                         return p.primitive == idl::PartPrimitive::planar_patch && p.seen_fraction > 0.0F &&
                                p.prior_mask != 0 && p.area_m2 > 0.0F;
                       }),
           "a planar patch with its seen fraction, area and prior mask");
  c.expect(last.unexplained_point_count > 0, "the final report carries the points no part explains");
  const std::size_t parameters = parameter_bytes(last.parts.size());
  c.expect(parameters < 2048, "parameters " + std::to_string(parameters) + " B < 2 KB");
  const double reduction = 12.0 * mesh.vertex_count / static_cast<double>(parameters);
  c.expect(reduction > kSeedReduction, "reduction " + std::to_string(reduction) + " x beats the seed's 6250 x");
  std::printf("%s\n", c.failed == 0 ? "every check passed" : "checks failed");
  return c.failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t vertices = 125000;
  std::string brick;
  std::filesystem::path configs = SFC_CONFIGS_DIR, scene;
  std::uint64_t seed = 1;
  bool check = false;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--check") == 0) check = true;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--vertices") == 0) vertices = std::stoul(argv[i + 1]);
    if (std::strcmp(argv[i], "--brick") == 0) brick = argv[i + 1];
    if (std::strcmp(argv[i], "--scene") == 0) scene = argv[i + 1];
    if (std::strcmp(argv[i], "--seed") == 0) seed = std::stoull(argv[i + 1]);
  }
  if (scene.empty()) scene = configs / "scenes" / "sedan_exhaust.yaml";
  const auto mesh = undercarriage(vertices);
  const double vertex_bytes = static_cast<double>(mesh.vertices.size()) * 12.0;
  const double mesh_bytes = vertex_bytes + static_cast<double>(mesh.faces.size()) * 12.0;

  const auto report = test::superquadric_report(1, 0);
  const auto encoded = idl::encode(report);
  const double parameter_bytes = 4 * 30.0 + 15 * 8.0;   // codes + the quantization table
  std::printf("superquadric report, 4 parts, no points\n");
  std::printf("  parameters: %.0f B quantized (60 floats = 240 B), whole report %zu B\n", parameter_bytes, encoded.size());
  std::printf("  raw mesh: %zu vertices (%.0f floats, %.0f B), %zu faces, %.0f B with faces\n", mesh.vertices.size(),
              vertex_bytes / 4, vertex_bytes, mesh.faces.size(), mesh_bytes);
  std::printf("  ratio vertex floats / 60 floats: %.0f x; raw mesh / whole report: %.0f x\n", vertex_bytes / 240.0,
              mesh_bytes / static_cast<double>(encoded.size()));

  const auto q = compress::quantize(test::exhaust_parts());
  std::printf("  quantization bound (step/2): size %.2g m, epsilon %.2g, angle %.2g rad, translation %.2g m\n",
              q.table.error_bound(0), q.table.error_bound(3), q.table.error_bound(6), q.table.error_bound(8));

  const double extent = compress::bounding_extent(mesh.vertices);
  for (int bits : {11, 14}) {
    auto t = Clock::now();
    const auto blob = compress::encode_mesh(mesh, {.position_bits = bits});
    const double encode_ms = ms_since(t);
    t = Clock::now();
    const auto back = compress::decode_mesh(blob);
    const double decode_ms = ms_since(t);
    const auto e = compress::geometric_error(mesh.vertices, back.vertices);
    std::printf("draco mesh %2d bits: %zu B, %.1f x smaller than raw, max error %.3g mm (bound %.3g mm), rms %.3g mm, "
                "encode %.0f ms, decode %.0f ms\n",
                bits, blob.size(), mesh_bytes / static_cast<double>(blob.size()), 1e3 * e.max,
                1e3 * std::sqrt(3.0) * compress::position_error_bound(extent, bits), 1e3 * e.rms, encode_ms, decode_ms);
  }
  for (int bits : {11, 14}) {
    auto t = Clock::now();
    const auto blob = compress::encode_points(mesh.vertices, {.position_bits = bits});
    const double encode_ms = ms_since(t);
    const auto back = compress::decode_points(blob);
    const auto e = compress::geometric_error(mesh.vertices, back);
    std::printf("draco points %2d bits: %zu B, %.1f x smaller than raw points, max error %.3g mm, encode %.0f ms\n", bits,
                blob.size(), vertex_bytes / static_cast<double>(blob.size()), 1e3 * e.max, encode_ms);
  }
  if (!brick.empty()) return measure_inspection(brick, configs, std::filesystem::absolute(scene), seed, check);
  return 0;
}
