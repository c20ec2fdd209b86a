#include "fit_report.hpp"

#include <cstdio>

namespace sfc::fit_tool {

nlohmann::json to_json(const superquadric::FitResult& fit, std::optional<int> label) {
  const auto& p = fit.parameters;
  nlohmann::json j;
  if (label) j["label"] = *label;
  j["parameters"] = {
      {"a1", p.size[0]},        {"a2", p.size[1]},        {"a3", p.size[2]},
      {"epsilon1", p.epsilon1}, {"epsilon2", p.epsilon2}, {"phi", p.rotation[0]},
      {"theta", p.rotation[1]}, {"psi", p.rotation[2]},   {"tx", p.translation[0]},
      {"ty", p.translation[1]}, {"tz", p.translation[2]}, {"kx", p.taper_x},
      {"ky", p.taper_y},        {"k", p.bend_curvature},  {"alpha", p.bend_angle}};
  j["parameter_array"] = p.to_array();
  j["residual"] = {{"mean", fit.residual.mean},     {"median", fit.residual.median}, {"p95", fit.residual.p95},
                   {"rms", fit.residual.rms},       {"max", fit.residual.max}};
  j["inlier_fraction"] = fit.inlier_fraction;
  j["iterations"] = fit.iterations;
  j["milliseconds"] = fit.milliseconds;
  j["points"] = fit.point_count;
  j["stop_reason"] = fit.stop_reason;
  return j;
}

std::string to_text(const superquadric::FitResult& fit, std::optional<int> label) {
  const auto& p = fit.parameters;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%s%zu points, %d iterations, %.1f ms (%s)\n"
                "  size      a1 %.4g  a2 %.4g  a3 %.4g\n"
                "  shape     e1 %.3f  e2 %.3f\n"
                "  rotation  phi %.4f  theta %.4f  psi %.4f (rad, Z-Y-Z)\n"
                "  position  %.4g %.4g %.4g\n"
                "  taper     kx %.3f  ky %.3f   bend k %.4g  alpha %.4f\n"
                "  residual  mean %.4g  median %.4g  p95 %.4g   inliers %.1f %%\n",
                label ? ("part " + std::to_string(*label) + ": ").c_str() : "", fit.point_count, fit.iterations,
                fit.milliseconds, fit.stop_reason.c_str(), p.size[0], p.size[1], p.size[2], p.epsilon1, p.epsilon2,
                p.rotation[0], p.rotation[1], p.rotation[2], p.translation[0], p.translation[1], p.translation[2],
                p.taper_x, p.taper_y, p.bend_curvature, p.bend_angle, fit.residual.mean, fit.residual.median,
                fit.residual.p95, 100 * fit.inlier_fraction);
  return buf;
}

}  // namespace sfc::fit_tool
