// sfc-fit POINTS [--cost solina|radial] [--deform none|taper|bend|all] [--viewpoint X Y Z]
//                [--json] [-o MESH.ply|MESH.obj]
// Fits one superquadric to the points of POINTS (PLY ascii/binary, PCD ascii/binary, or text whose
// first three columns are x y z), or one per label when the PLY has a `label` vertex property.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "fit_report.hpp"
#include "sfc/geometry/point_io.hpp"
#include "sfc/superquadric/mesh.hpp"
#include "sfc/superquadric/multi_part.hpp"

namespace sq = sfc::superquadric;

int main(int argc, char** argv) {
  CLI::App app{"Fit superquadrics (15 parameters: size, shape, pose, tapering, bending) to a point cloud.", "sfc-fit"};
  app.set_version_flag("--version", "sfc-fit " SFC_VERSION);
  std::string input, output, cost = "radial", deform = "none";
  std::vector<double> viewpoint;
  bool json = false, no_robust = false;
  int max_iterations = 60, resolution = 48;
  double error_threshold = 0;
  std::size_t min_points = 50;
  app.add_option("POINTS", input, "points: .ply (ascii/binary, optional 'label' property), .pcd (ascii/binary) or x y z text")
      ->required();
  app.add_option("--cost", cost, "cost function: solina (eq. 5) or radial (eq. 9)")
      ->check(CLI::IsMember({"solina", "radial"}))
      ->capture_default_str();
  app.add_option("--deform", deform, "global deformations to fit")
      ->check(CLI::IsMember({"none", "taper", "bend", "all"}))
      ->capture_default_str();
  app.add_option("--viewpoint", viewpoint, "sensor position X Y Z: the line of sight to each point is free space")
      ->expected(3);
  app.add_flag("--json", json, "print JSON instead of text");
  app.add_option("-o,--output", output, "write the fitted surface(s) as a closed triangle mesh (.ply or .obj)");
  app.add_option("--max-iterations", max_iterations, "refinement iteration limit")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--error-threshold", error_threshold, "stop once the RMS radial residual is below this (0: off)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--no-robust", no_robust, "turn the EM outlier model off");
  app.add_option("--min-points", min_points, "labeled input: labels with fewer points are dropped")->capture_default_str();
  app.add_option("--resolution", resolution, "mesh resolution for -o (6 * r^2 quads per part)")
      ->check(CLI::Range(2, 1024))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  if (!output.empty()) {
    const auto ext = std::filesystem::path(output).extension().string();
    if (ext != ".ply" && ext != ".obj") {
      std::cerr << "sfc-fit: -o " << output << ": unknown mesh format '" << ext << "'; valid: .ply or .obj\n";
      return 2;
    }
  }

  sq::MultiPartOptions options;
  options.fit.cost = cost == "solina" ? sq::Cost::kSolina : sq::Cost::kRadial;
  options.fit.deformation = deform == "taper" ? sq::Deformation::kTaper
                            : deform == "bend" ? sq::Deformation::kBend
                            : deform == "all"  ? sq::Deformation::kAll
                                               : sq::Deformation::kNone;
  if (viewpoint.size() == 3) options.fit.viewpoint = Eigen::Vector3d(viewpoint[0], viewpoint[1], viewpoint[2]);
  options.fit.robust = !no_robust;
  options.fit.max_iterations = max_iterations;
  options.fit.error_threshold = error_threshold;
  options.min_points = min_points;

  sfc::geometry::PointCloud cloud;
  try {
    cloud = sfc::geometry::read_points(input);
  } catch (const std::exception& e) {
    std::cerr << "sfc-fit: " << e.what() << "\n";
    return 1;
  }
  if (cloud.empty()) {
    std::cerr << "sfc-fit: " << input << ": no points with finite coordinates; a fit needs at least 11\n";
    return 1;
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud.positions) points.push_back(p.cast<double>());

  sq::SurfaceMesh mesh;
  nlohmann::json out;
  try {
    if (cloud.has_labels()) {
      const auto result = sq::fit_parts(points, cloud.labels, options);
      out["parts"] = nlohmann::json::array();
      for (const auto& part : result.fitted) {
        out["parts"].push_back(sfc::fit_tool::to_json(part.fit, part.label));
        if (!json) std::cout << sfc::fit_tool::to_text(part.fit, part.label);
        if (!output.empty()) sq::append(mesh, sq::surface_mesh(part.fit.parameters, resolution));
      }
      out["dropped"] = nlohmann::json::array();
      for (const auto& d : result.dropped) {
        out["dropped"].push_back({{"label", d.label}, {"points", d.point_count}, {"reason", d.reason}});
        if (!json) std::cout << "part " << d.label << ": dropped (" << d.point_count << " points): " << d.reason << "\n";
      }
      out["milliseconds"] = result.milliseconds;
      if (result.fitted.empty()) {
        std::cerr << "sfc-fit: " << input << ": no label has enough points to fit (--min-points " << min_points << ")\n";
        if (json) std::cout << out.dump(2) << "\n";
        return 1;
      }
    } else {
      const auto fit = sq::fit_superquadric(points, options.fit);
      out = sfc::fit_tool::to_json(fit);
      if (!json) std::cout << sfc::fit_tool::to_text(fit);
      if (!output.empty()) mesh = sq::surface_mesh(fit.parameters, resolution);
    }
  } catch (const sq::FitError& e) {
    std::cerr << "sfc-fit: " << input << ": " << e.what() << "\n";
    return 1;
  }
  if (json) std::cout << out.dump(2) << "\n";
  if (!output.empty()) {
    try {
      if (std::filesystem::path(output).extension() == ".obj") sq::write_obj(mesh, output);
      else sq::write_ply(mesh, output);
    } catch (const std::exception& e) {
      std::cerr << "sfc-fit: " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}
