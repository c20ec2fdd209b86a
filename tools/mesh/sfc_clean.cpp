// sfc-clean MESH -o OUT: remove outliers and small components, Taubin-smooth, fill small holes.
#include "cli_support.hpp"

#include "sfc/geometry/mesh_cleaning.hpp"
#include "sfc/geometry/normals.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Clean a mesh: outliers, small components, smoothing, small holes (sfc clean)"};
  app.set_version_flag("--version", "sfc-clean " SFC_VERSION);
  std::string input, output;
  int min_component = 100, outlier_k = 0, holes = 0;
  double outlier_sigmas = 3.0;
  bool ascii = false;
  sfc::geometry::TaubinOptions taubin;
  taubin.iterations = 0;
  app.add_option("MESH", input, "input mesh (PLY)")->required();
  app.add_option("-o,--output", output, "output mesh (.ply or .obj)")->required();
  app.add_option("--min-component", min_component, "components with fewer vertices are removed")->check(CLI::NonNegativeNumber);
  app.add_option("--outlier-neighbours", outlier_k, "k of the statistical outlier filter (0: off)")->check(CLI::NonNegativeNumber);
  app.add_option("--outlier-sigmas", outlier_sigmas, "outlier threshold in standard deviations");
  app.add_option("--smooth", taubin.iterations, "Taubin lambda|mu iterations (0: off)")->check(CLI::NonNegativeNumber);
  app.add_option("--lambda", taubin.lambda, "Taubin lambda");
  app.add_option("--mu", taubin.mu, "Taubin mu (negative, |mu| > lambda)");
  app.add_option("--fill-holes", holes, "fill holes with at most this many boundary edges (0: off)")->check(CLI::NonNegativeNumber);
  app.add_flag("--ascii", ascii, "ascii PLY");
  CLI11_PARSE(app, argc, argv);

  auto mesh = sfc::mesh_cli::load_mesh_or_points(input);
  const std::size_t v0 = mesh.vertex_count(), f0 = mesh.triangle_count();
  std::size_t outliers = 0, small = 0, filled = 0;
  if (outlier_k > 0) outliers = sfc::geometry::remove_outlier_vertices(mesh, outlier_k, outlier_sigmas);
  if (min_component > 0) small = sfc::geometry::remove_small_components(mesh, min_component);
  if (taubin.iterations > 0) sfc::geometry::taubin_smooth(mesh, taubin);
  if (holes > 0) filled = sfc::geometry::fill_small_holes(mesh, holes);
  sfc::geometry::compute_vertex_normals(mesh);
  sfc::mesh_cli::save_mesh(output, mesh, ascii);
  std::cout << v0 << " vertices, " << f0 << " triangles: removed " << outliers << " outliers and " << small
            << " vertices of small components, " << taubin.iterations << " smoothing iterations, filled " << filled
            << " holes -> " << mesh.vertex_count() << " vertices, " << mesh.triangle_count() << " triangles -> " << output
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return sfc::mesh_cli::run_tool("sfc-clean", run, argc, argv); }
