#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "sfc/idl/c_conversion.hpp"
#include "sfc/listen/printing.hpp"
#include "sfc/listen/reconstruction.hpp"
#include "sfc/listen/render.hpp"
#include "sfc/listen/scene_files.hpp"
#include "sfc/listen/sequence_tracker.hpp"
#include "sample_reports.hpp"
#include "superquadric_reports.hpp"
#include "temp_directory.hpp"

using namespace sfc;
using Kind = listen::SequenceEvent::Kind;

TEST(ListenSequence, GapsDuplicatesAndLateArrivals) {
  listen::SequenceTracker t;
  EXPECT_EQ(t.observe("a", 5).kind, Kind::first);   // a late joiner starts mid-stream
  EXPECT_EQ(t.observe("a", 6).kind, Kind::next);
  const auto gap = t.observe("a", 9);
  EXPECT_EQ(gap.kind, Kind::gap);
  EXPECT_EQ(gap.missing_from, 7U);
  EXPECT_EQ(gap.missing_to, 8U);
  EXPECT_EQ(t.missing(), 2U);
  EXPECT_EQ(t.observe("a", 7).kind, Kind::late);
  EXPECT_EQ(t.observe("a", 7).kind, Kind::duplicate);
  EXPECT_EQ(t.observe("a", 6).kind, Kind::duplicate);
  EXPECT_EQ(t.observe("b", 1).kind, Kind::first);   // streams are independent
  EXPECT_EQ(t.missing(), 1U);
  EXPECT_EQ(t.duplicates(), 2U);
}

TEST(ListenReconstruction, PartsComeBackWithinTheQuantizationBound) {
  const auto report = test::superquadric_report(1, 150);
  const auto scene = listen::reconstruct(report, 8);
  const auto truth = test::exhaust_parts();
  ASSERT_EQ(scene.parts.size(), truth.size());
  for (std::size_t p = 0; p < truth.size(); ++p) {
    for (std::size_t i = 0; i < compress::kParameterCount; ++i) {
      EXPECT_LE(std::abs(scene.parts[p].parameters[i] - truth[p][i]), scene.parts[p].error_bound[i] * (1 + 1e-12));
    }
    EXPECT_EQ(scene.parts[p].mesh.triangles.size(), 6U * 8U * 8U * 2U);
  }
  EXPECT_EQ(scene.unexplained_points.size(), 150U);
}

TEST(ListenReconstruction, PointCountDisagreeingWithTheBlobIsMalformed) {
  auto report = test::superquadric_report(3, 150);
  report.unexplained_point_count = 151;
  try {
    listen::reconstruct(report);
    FAIL();
  } catch (const idl::MalformedSample& e) {
    EXPECT_NE(std::string(e.what()).find("unexplained_point_count = 151 but the Draco blob holds 150 points"),
              std::string::npos)
        << e.what();
  }
  report = test::superquadric_report(4, 10);
  report.unexplained_points_draco[0] ^= 0xff;
  EXPECT_THROW(listen::reconstruct(report), idl::MalformedSample);
}

TEST(ListenRender, PartsAreDrawnOverABackgroundAndPointsAreVisible) {
  listen::Reconstruction scene;
  listen::PartGeometry sphere;
  sphere.mesh = superquadric::surface_mesh(superquadric::Parameters{}, 16);   // unit sphere at the origin
  scene.parts.push_back(sphere);
  scene.unexplained_points = {{3.0F, 0.0F, 0.0F}};
  const auto image = listen::render(scene, {.width = 200, .height = 100, .view_direction = {0, 1, 0}, .point_size = 3});
  // Looking along +y with z up, +x is to the right: the scene spans x in [-1, 3], fitted to 90 % of
  // the height (scale 45 px/m), so the sphere's centre is at pixel x = 100 - 45 and the point near 190.
  EXPECT_EQ(image.pixel(0, 0), listen::kBackground);
  EXPECT_NE(image.pixel(55, 50), listen::kBackground);
  const auto centre = image.pixel(55, 50);
  EXPECT_GT(centre[2], centre[0]) << "the first part is blue";
  bool point_seen = false;
  for (int x = image.width - 20; x < image.width; ++x)
    for (int y = 0; y < image.height; ++y) point_seen |= image.pixel(x, y) == listen::kPointColour;
  EXPECT_TRUE(point_seen);

  test::TempDirectory dir("sfc-listen-png");
  listen::write_png(image, dir.path() / "scene.png");
  std::ifstream png(dir.path() / "scene.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(ListenSceneFiles, PlyAndGltfDescribeTheSameGeometry) {
  const auto scene = listen::reconstruct(test::superquadric_report(1, 40), 6);
  test::TempDirectory dir("sfc-listen-files");
  listen::write_ply(scene, dir.path() / "s.ply");
  listen::write_gltf(scene, dir.path() / "s.gltf");
  std::size_t vertices = 40, faces = 0;
  for (const auto& p : scene.parts) vertices += p.mesh.vertices.size(), faces += p.mesh.triangles.size();

  std::ifstream ply(dir.path() / "s.ply", std::ios::binary);
  std::string line, header;
  while (std::getline(ply, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("element vertex " + std::to_string(vertices) + "\n"), std::string::npos) << header;
  EXPECT_NE(header.find("element face " + std::to_string(faces) + "\n"), std::string::npos) << header;
  const auto body_start = ply.tellg();
  ply.seekg(0, std::ios::end);
  EXPECT_EQ(static_cast<std::size_t>(ply.tellg() - body_start), vertices * 15 + faces * 13);

  const auto gltf = nlohmann::json::parse(std::ifstream(dir.path() / "s.gltf"));
  EXPECT_EQ(gltf["asset"]["version"], "2.0");
  ASSERT_EQ(gltf["meshes"].size(), scene.parts.size() + 1);
  EXPECT_EQ(gltf["meshes"].back()["primitives"][0]["mode"], 0);   // points
  std::size_t gltf_faces = 0;
  for (std::size_t m = 0; m < scene.parts.size(); ++m) {
    const int indices = gltf["meshes"][m]["primitives"][0]["indices"];
    gltf_faces += gltf["accessors"][indices]["count"].get<std::size_t>() / 3;
  }
  EXPECT_EQ(gltf_faces, faces);
  const std::string uri = gltf["buffers"][0]["uri"];
  const std::size_t prefix = std::string("data:application/octet-stream;base64,").size();
  EXPECT_EQ((uri.size() - prefix) / 4 * 3 - (uri.back() == '=' ? 1 : 0) - (uri[uri.size() - 2] == '=' ? 1 : 0),
            gltf["buffers"][0]["byteLength"].get<std::size_t>());
}

TEST(ListenSceneFiles, GltfPartsAreDracoMeshesThatDecodeToTheirAccessors) {
  const auto scene = listen::reconstruct(test::superquadric_report(1, 40), 16);
  test::TempDirectory dir("sfc-listen-draco");
  listen::write_gltf(scene, dir.path() / "draco.gltf");
  listen::write_gltf(scene, dir.path() / "plain.gltf", {.draco = false});
  const auto draco = nlohmann::json::parse(std::ifstream(dir.path() / "draco.gltf"));
  const auto plain = nlohmann::json::parse(std::ifstream(dir.path() / "plain.gltf"));
  EXPECT_FALSE(plain.contains("extensionsUsed"));
  ASSERT_EQ(draco["extensionsRequired"], nlohmann::json::array({"KHR_draco_mesh_compression"}));
  EXPECT_LT(draco["buffers"][0]["byteLength"].get<std::size_t>(), plain["buffers"][0]["byteLength"].get<std::size_t>() / 2);

  // Decode each part's bitstream from the embedded buffer: it matches its accessors and the part.
  const std::string uri = draco["buffers"][0]["uri"];
  const std::string b64 = uri.substr(uri.find(',') + 1);
  std::vector<std::uint8_t> buffer;
  int bits = 0, value = 0;
  for (char c : b64) {
    const auto pos = std::string("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/").find(c);
    if (pos == std::string::npos) break;
    value = (value << 6) | static_cast<int>(pos), bits += 6;
    if (bits >= 8) buffer.push_back(static_cast<std::uint8_t>((value >> (bits -= 8)) & 0xFF));
  }
  for (std::size_t m = 0; m < scene.parts.size(); ++m) {
    const auto& primitive = draco["meshes"][m]["primitives"][0];
    ASSERT_TRUE(primitive.contains("extensions")) << "part " << m << " was not compressed";
    const auto& ext = primitive["extensions"]["KHR_draco_mesh_compression"];
    const auto& view = draco["bufferViews"][ext["bufferView"].get<std::size_t>()];
    const std::size_t offset = view["byteOffset"], length = view["byteLength"];
    const auto mesh = compress::decode_mesh(std::span(buffer).subspan(offset, length));
    EXPECT_EQ(mesh.faces.size(), scene.parts[m].mesh.triangles.size());
    EXPECT_EQ(draco["accessors"][primitive["attributes"]["POSITION"].get<std::size_t>()]["count"], mesh.vertices.size());
    EXPECT_EQ(draco["accessors"][primitive["indices"].get<std::size_t>()]["count"], 3 * mesh.faces.size());
    EXPECT_FALSE(draco["accessors"][primitive["indices"].get<std::size_t>()].contains("bufferView"));
  }
  EXPECT_EQ(draco["meshes"].back()["primitives"][0]["mode"], 0);   // the points stay a plain POINTS primitive
}

namespace {

// A floor-pan sheet (1.6 x 0.9 m, 2 mm thick, turned 0.3 rad about z) at z = 0 and a pipe along x
// 12 cm under it, as a vehicle report has them (z up, the scanner below).
idl::SuperquadricReport sheet_and_pipe(bool with_pipe) {
  std::vector<compress::ParameterVector> values = {
      {0.8, 0.45, 0.001, 0.1, 0.1, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};
  if (with_pipe) values.push_back({0.04, 0.04, 0.6, 0.2, 1.0, 0.0, 1.5707963, 0.0, 0.1, 0.0, -0.12, 0.0, 0.0, 0.0, 0.0});
  idl::SuperquadricReport r = test::report_of_parts(values);
  r.parts[0].primitive = idl::PartPrimitive::planar_patch;
  return r;
}

bool bluish(const std::array<std::uint8_t, 3>& c) { return c != listen::kBackground && c[2] > c[0]; }
bool reddish(const std::array<std::uint8_t, 3>& c) { return c != listen::kBackground && c[0] > c[2]; }

}  // namespace

TEST(ListenReconstruction, APlanarPatchIsTheThinBoxItsParametersDescribe) {
  const auto scene = listen::reconstruct(sheet_and_pipe(false), 24);
  ASSERT_EQ(scene.parts.size(), 1U);
  EXPECT_EQ(scene.parts[0].primitive, idl::PartPrimitive::planar_patch);
  // In the sheet's own frame (turned back by 0.3 rad) its vertices span 2 a1 x 2 a2 x 2 a3.
  const Eigen::Matrix3d back = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& v : scene.parts[0].mesh.vertices) {
    const Eigen::Vector3d local = back * v;
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  EXPECT_NEAR(hi.x() - lo.x(), 1.6, 1e-4);
  EXPECT_NEAR(hi.y() - lo.y(), 0.9, 1e-4);
  EXPECT_NEAR(hi.z() - lo.z(), 0.002, 1e-5);
  // A box, not a pillow: the surface is the two faces of the sheet, corners rounded by epsilon 0.1.
  EXPECT_NEAR(superquadric::area(scene.parts[0].mesh), 2 * 1.6 * 0.9, 0.05 * 2 * 1.6 * 0.9);
}

TEST(ListenRender, TheWholeModelIsSeenFromBelowLikeTheScannerSeesIt) {
  // The sheet alone: its lower face fills its footprint, foreshortened by the 20 degree tilt.
  const listen::RenderOptions options;
  const auto sheet = listen::reconstruct(sheet_and_pipe(false), 24);
  const auto image = listen::render(sheet, options);
  EXPECT_EQ(image.width, 1200);
  std::size_t filled = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) filled += bluish(image.pixel(x, y));
  // The camera fits the projected extent to 90 % of the picture (render.cpp): the same scale here.
  const Eigen::Vector3d forward = Eigen::Vector3d(options.view_direction[0], options.view_direction[1],
                                                  options.view_direction[2]).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized(), up = right.cross(forward);
  EXPECT_NEAR(right.x(), 1.0, 1e-9) << "x, the vehicle's long axis, runs across the picture";
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& v : sheet.parts[0].mesh.vertices) {
    x0 = std::min(x0, v.dot(right)), x1 = std::max(x1, v.dot(right));
    y0 = std::min(y0, v.dot(up)), y1 = std::max(y1, v.dot(up));
  }
  const double scale = 0.9 * std::min(options.width / (x1 - x0), options.height / (y1 - y0));
  const double expected = 1.6 * 0.9 * std::abs(forward.z()) * scale * scale;
  EXPECT_NEAR(static_cast<double>(filled), expected, 0.04 * expected);

  // With the pipe under it: from below the pipe is in front of the sheet; from above it is hidden.
  const auto both = listen::reconstruct(sheet_and_pipe(true), 24);
  const auto below = listen::render(both, options);
  listen::RenderOptions above = options;
  for (double& d : above.view_direction) d = -d;
  const auto from_above = listen::render(both, above);
  std::size_t pipe_below = 0, pipe_above = 0, sheet_below = 0;
  for (int y = 0; y < below.height; ++y)
    for (int x = 0; x < below.width; ++x) {
      pipe_below += reddish(below.pixel(x, y));
      sheet_below += bluish(below.pixel(x, y));
      pipe_above += reddish(from_above.pixel(x, y));
    }
  EXPECT_GT(pipe_below, 5000U);
  EXPECT_GT(sheet_below, 50000U);
  // From above only the two ends of the pipe stick out past the sheet (1.2 m long, the sheet's
  // footprint covers most of it).
  EXPECT_LT(pipe_above, pipe_below / 2);
}

TEST(ListenPrinting, AReportSaysItsInspectionAndEachPartItsPrimitiveAndSeenFraction) {
  const auto report = test::sample_report(7, 2);   // final, 3 passes, a patch and a superquadric
  const std::string text = listen::format_report(report, listen::part_parameters(report), 1.0, false);
  EXPECT_NE(text.find("inspection 81985529216486902 final after pass 7"), std::string::npos) << text;
  EXPECT_NE(text.find("3 passes  coverage 87.0 %  registration rms 1.20 mm"), std::string::npos) << text;
  EXPECT_NE(text.find("part 1 planar patch seen 25 %: size"), std::string::npos) << text;
  EXPECT_NE(text.find("part 2 superquadric seen 38 %: size"), std::string::npos) << text;
  const auto progress = test::sample_report(8, 1);
  EXPECT_NE(listen::format_report(progress, listen::part_parameters(progress), 1.0, false).find(" provisional after pass 7"),
            std::string::npos);
  // Without an inspection (the per-image chain): neither the inspection nor a seen fraction.
  auto plain = test::sample_report(9, 1);
  plain.inspection = {};
  plain.parts[0].seen_fraction = 0.0F;
  const std::string plain_text = listen::format_report(plain, listen::part_parameters(plain), 1.0, false);
  EXPECT_EQ(plain_text.find("inspection"), std::string::npos) << plain_text;
  EXPECT_EQ(plain_text.find("coverage"), std::string::npos) << plain_text;
  EXPECT_NE(plain_text.find("part 1 planar patch: size"), std::string::npos) << plain_text;

  const auto json = nlohmann::json::parse(listen::format_report(report, listen::part_parameters(report), 1.0, true));
  EXPECT_EQ(json["inspection"]["inspection_id"].get<std::uint64_t>(), report.inspection.inspection_id);
  EXPECT_EQ(json["inspection"]["final_model"], true);
  EXPECT_EQ(json["inspection"]["pass_count"], 3);
  EXPECT_EQ(json["parts"][0]["primitive"], "planar_patch");
  EXPECT_EQ(json["parts"][1]["primitive"], "superquadric");
  EXPECT_FLOAT_EQ(json["parts"][1]["seen_fraction"].get<float>(), 0.375F);
  EXPECT_EQ(json["parts"][0]["prior_mask"], 0x781C);
}
