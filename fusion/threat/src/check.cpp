#include "sfc/threat/check.hpp"

#include "sfc/threat/underside.hpp"

#include <sfc/geometry/point_sampling.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sfc::threat {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Erosion then dilation by `r` cells (4-neighbourhood steps): slivers narrower than 2r + 1 go.
std::vector<std::uint8_t> open(const std::vector<std::uint8_t>& mask, int w, int h, int r) {
  auto step = [&](const std::vector<std::uint8_t>& in, bool erode) {
    std::vector<std::uint8_t> out(in.size(), 0);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * w + i;
        auto at = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && in[static_cast<std::size_t>(y) * w + x]; };
        const bool n = at(i - 1, j), s = at(i + 1, j), e = at(i, j - 1), o = at(i, j + 1);
        out[k] = erode ? (in[k] && n && s && e && o) : (in[k] || n || s || e || o);
      }
    return out;
  };
  std::vector<std::uint8_t> m = mask;
  for (int k = 0; k < r; ++k) m = step(m, true);
  for (int k = 0; k < r; ++k) m = step(m, false);
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = m[k] && mask[k];  // never grow past what was flagged
  return m;
}

// The yaw (about the vehicle frame's z axis), x-y shift and height change that best overlay the
// inspection's underside on the reference's, searched on a coarse grid. Each map's median height
// is taken out first, so the search does not depend on where each frame put its floor; the cost
// of a placement is the mean over the cells both cover of min(|height difference|, 3 cm), and a
// placement must cover a third of the smaller map.
Eigen::Matrix4d coarse_alignment(const std::vector<Eigen::Vector3f>& reference, const std::vector<Eigen::Vector3f>& inspection,
                                 const CheckOptions& o) {
  constexpr double kCap = 0.03;
  const double cell = o.coarse_cell;
  const int reach = static_cast<int>(std::ceil(o.max_shift / cell));
  // One grid for every yaw: the reference's extent grown by the search's reach.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& p : reference) lo = lo.cwiseMin(p.head<2>().cast<double>()), hi = hi.cwiseMax(p.head<2>().cast<double>());
  lo.array() -= (reach + 2) * cell, hi.array() += (reach + 2) * cell;
  const int w = static_cast<int>((hi.x() - lo.x()) / cell) + 1, h = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
  auto lowest = [&](const std::vector<Eigen::Vector3f>& pts, const Eigen::Matrix2d& rot) {
    std::vector<float> z(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::quiet_NaN());
    for (const auto& p : pts) {
      const Eigen::Vector2d q = rot * p.head<2>().cast<double>();
      const int i = static_cast<int>((q.x() - lo.x()) / cell), j = static_cast<int>((q.y() - lo.y()) / cell);
      if (i < 0 || j < 0 || i >= w || j >= h) continue;
      float& c = z[static_cast<std::size_t>(j) * w + i];
      if (std::isnan(c) || p.z() < c) c = p.z();
    }
    std::vector<double> seen;
    for (float v : z)
      if (!std::isnan(v)) seen.push_back(v);
    const double m = median(seen);
    for (float& v : z) v = static_cast<float>(v - m);
    return std::pair{z, seen.size()};
  };
  const auto [ref, ref_cells] = lowest(reference, Eigen::Matrix2d::Identity());
  double best_cost = std::numeric_limits<double>::infinity(), best_yaw = 0;
  int best_di = 0, best_dj = 0;
  const int yaw_steps = static_cast<int>(std::floor(o.max_yaw_deg));
  for (int k = -yaw_steps; k <= yaw_steps; ++k) {
    const double yaw = k * std::numbers::pi / 180;
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(yaw).toRotationMatrix();
    const auto [ins, ins_cells] = lowest(inspection, rot);
    const double min_common = std::min(ref_cells, ins_cells) / 3.0;
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        double cost = 0;
        std::size_t common = 0;
        for (int j = std::max(0, dj); j < std::min(h, h + dj); ++j) {
          const float* r = &ref[static_cast<std::size_t>(j) * w];
          const float* s = &ins[static_cast<std::size_t>(j - dj) * w];
          for (int i = std::max(0, di); i < std::min(w, w + di); ++i) {
            const float a = r[i], b = s[i - di];
            if (std::isnan(a) || std::isnan(b)) continue;
            cost += std::min<double>(std::abs(a - b), kCap);
            ++common;
          }
        }
        if (static_cast<double>(common) < min_common) continue;
        cost /= static_cast<double>(common);
        if (cost < best_cost) best_cost = cost, best_yaw = yaw, best_di = di, best_dj = dj;
      }
  }
  // The height change: the median difference once placed.
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = Eigen::AngleAxisd(best_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t(0, 3) = best_di * cell;
  t(1, 3) = best_dj * cell;
  {
    std::vector<Eigen::Vector3f> placed;
    placed.reserve(inspection.size());
    for (const auto& p : inspection) placed.push_back((t.topLeftCorner<3, 3>() * p.cast<double>() + t.topRightCorner<3, 1>()).cast<float>());
    const auto grid = UndersideGrid::covering({reference, placed}, cell);
    const auto a = grid.lowest(reference), b = grid.lowest(placed);
    std::vector<double> d;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (!std::isnan(a[k]) && !std::isnan(b[k])) d.push_back(static_cast<double>(a[k]) - b[k]);
    t(2, 3) = median(d);
  }
  return t;
}

}  // namespace

const char* level_name(Level level) {
  switch (level) {
    case Level::kInfo: return "info";
    case Level::kWarning: return "warning";
    case Level::kAlarm: return "alarm";
  }
  return "?";
}

std::string CheckOptions::check() const {
  auto positive = [](const char* name, double v) -> std::string {
    return v > 0 ? "" : std::string(name) + " = " + std::to_string(v) + ". Violated constraint: " + name + " > 0";
  };
  for (auto [name, v] : {std::pair{"cell", cell}, {"noise_sigmas", noise_sigmas}, {"min_threshold", min_threshold},
                         {"max_registration_rms", max_registration_rms}})
    if (auto why = positive(name, v); !why.empty()) return why;
  if (open_cells < 0) return "open_cells = " + std::to_string(open_cells) + ". Violated constraint: open_cells >= 0";
  if (min_area_m2 < 0 || min_volume_m3 < 0) return "min_area_m2 and min_volume_m3 must be >= 0";
  if (!(coarse_cell > 0) || !(max_shift >= 0) || !(max_yaw_deg >= 0 && max_yaw_deg <= 45))
    return "coarse search: coarse_cell = " + std::to_string(coarse_cell) + ", max_shift = " + std::to_string(max_shift) +
           ", max_yaw_deg = " + std::to_string(max_yaw_deg) +
           ". Violated constraint: coarse_cell > 0, max_shift >= 0, 0 <= max_yaw_deg <= 45";
  if (registration_points < 50)
    return "registration_points = " + std::to_string(registration_points) + ". Violated constraint: registration_points >= 50";
  if (auto why = icp.check(); !why.empty()) return "icp: " + why;
  return {};
}

std::string Finding::describe() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s %.2f x %.2f x %.2f m (%.2f L) at (%.2f, %.2f, %.2f) m, confidence %.2f",
                kind == Kind::kAdded ? "added" : "missing", size.x(), size.y(), size.z(), volume_m3 * 1e3, centre.x(),
                centre.y(), centre.z(), confidence);
  return buf;
}

std::string CheckResult::summary() const {
  std::string s;
  if (!registered) s = "registration failed (rms " + std::to_string(registration_rms * 1e3).substr(0, 5) + " mm): ";
  const auto added = std::count_if(findings.begin(), findings.end(), [](const Finding& f) { return f.kind == Finding::Kind::kAdded; });
  const auto missing = static_cast<long>(findings.size()) - added;
  if (findings.empty()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "clean: %zu cells compared, threshold %.1f mm (noise %.2f mm)", common_cells,
                  threshold * 1e3, noise_sigma * 1e3);
    return s + buf;
  }
  s += std::to_string(added) + " added, " + std::to_string(missing) + " missing";
  for (const auto& f : findings) {
    const std::string next = "; " + f.describe();
    if (s.size() + next.size() > 255) break;
    s += next;
  }
  return s;
}

geometry::PointCloud sample_underside(const geometry::TriangleMesh& model, double spacing) {
  return geometry::voxel_sample(model.to_point_cloud(), spacing);
}

CheckResult check_underside(const geometry::PointCloud& reference, const geometry::PointCloud& inspection,
                            const CheckOptions& o) {
  if (auto why = o.check(); !why.empty()) throw std::invalid_argument("CheckOptions: " + why);
  if (!reference.has_normals() || !inspection.has_normals())
    throw std::invalid_argument("check_underside: both surfaces need normals");
  CheckResult r;

  // Registration, inspection onto reference: coarse, then ICP.
  const auto source = geometry::normal_space_sample(inspection, o.registration_points);
  if (source.size() >= 50 && reference.size() >= 50) {
    r.coarse = coarse_alignment(reference.positions, inspection.positions, o);
    const auto icp = geometry::register_point_to_plane(source, reference, r.coarse, o.icp);
    r.registration = icp.transform;
    r.registration_rms = icp.rms;
    r.registration_overlap = icp.overlap;
    r.registered = icp.converged && icp.rms <= o.max_registration_rms && icp.overlap >= o.min_registration_overlap;
  }
  std::vector<Eigen::Vector3f> moved(inspection.positions.size());
  const Eigen::Matrix3f R = r.registration.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = r.registration.topRightCorner<3, 1>().cast<float>();
  for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = R * inspection.positions[i] + t;

  // The two undersides, cell by cell.
  const auto grid = UndersideGrid::covering({reference.positions, moved}, o.cell);
  const auto ref = grid.lowest(reference.positions), now = grid.lowest(moved);
  std::vector<double> diff;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const bool a = !std::isnan(ref[k]), b = !std::isnan(now[k]);
    if (a && b) diff.push_back(static_cast<double>(now[k]) - ref[k]);
    r.reference_only_cells += a && !b;
    r.inspection_only_cells += b && !a;
  }
  r.common_cells = diff.size();
  const double centre = median(diff);
  std::vector<double> spread;
  spread.reserve(diff.size());
  for (double d : diff) spread.push_back(std::abs(d - centre));
  r.noise_sigma = 1.4826 * median(spread);
  r.threshold = std::max(o.min_threshold, o.noise_sigmas * r.noise_sigma);

  for (const auto kind : {Finding::Kind::kAdded, Finding::Kind::kMissing}) {
    std::vector<std::uint8_t> mask(grid.size(), 0);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (std::isnan(ref[k]) || std::isnan(now[k])) continue;
      const double d = static_cast<double>(now[k]) - ref[k];
      mask[k] = kind == Finding::Kind::kAdded ? d < -r.threshold : d > r.threshold;
    }
    mask = open(mask, grid.width(), grid.height(), o.open_cells);
    std::vector<int> component(grid.size(), -1);
    std::vector<std::size_t> stack;
    std::vector<Finding> found;
    for (std::size_t seed = 0; seed < grid.size(); ++seed) {
      if (!mask[seed] || component[seed] >= 0) continue;
      std::vector<std::size_t> cells;
      stack.assign(1, seed);
      component[seed] = 0;
      while (!stack.empty()) {
        const std::size_t k = stack.back();
        stack.pop_back();
        cells.push_back(k);
        const int i = static_cast<int>(k % grid.width()), j = static_cast<int>(k / grid.width());
        for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= grid.width() || b >= grid.height()) continue;
          const std::size_t n = static_cast<std::size_t>(b) * grid.width() + a;
          if (mask[n] && component[n] < 0) component[n] = 0, stack.push_back(n);
        }
      }
      Finding f;
      f.kind = kind;
      const double cell_area = o.cell * o.cell;
      f.area_m2 = static_cast<double>(cells.size()) * cell_area;
      Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300), c = Eigen::Vector2d::Zero();
      double z = 0, tallest = 0;
      std::vector<double> heights;
      for (std::size_t k : cells) {
        const double d = std::abs(static_cast<double>(now[k]) - ref[k]);
        heights.push_back(d);
        f.volume_m3 += d * cell_area;
        tallest = std::max(tallest, d);
        const Eigen::Vector2d p = grid.centre(k);
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), c += p;
        z += 0.5 * (static_cast<double>(now[k]) + ref[k]);
      }
      const double n = static_cast<double>(cells.size());
      f.centre = Eigen::Vector3d(c.x() / n, c.y() / n, z / n);
      f.size = Eigen::Vector3d(hi.x() - lo.x() + o.cell, hi.y() - lo.y() + o.cell, tallest);
      f.confidence = std::clamp(median(heights) / r.threshold - 1.0, 0.0, 1.0);
      if (f.area_m2 >= o.min_area_m2 && f.volume_m3 >= o.min_volume_m3) found.push_back(f);
    }
    std::sort(found.begin(), found.end(), [](const Finding& a, const Finding& b) { return a.volume_m3 > b.volume_m3; });
    r.findings.insert(r.findings.end(), found.begin(), found.end());
  }
  const bool added = std::any_of(r.findings.begin(), r.findings.end(), [](const Finding& f) { return f.kind == Finding::Kind::kAdded; });
  r.level = added ? Level::kAlarm : (!r.findings.empty() || !r.registered) ? Level::kWarning : Level::kInfo;
  return r;
}

}  // namespace sfc::threat
