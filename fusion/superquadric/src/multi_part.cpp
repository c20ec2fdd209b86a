#include "sfc/superquadric/multi_part.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

namespace sfc::superquadric {

MultiPartResult fit_parts(std::span<const Eigen::Vector3d> points, std::span<const int> labels,
                          const MultiPartOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (points.size() != labels.size()) {
    throw FitError("fit_parts: " + std::to_string(points.size()) + " points but " + std::to_string(labels.size()) +
                   " labels. Violated constraint: one label per point");
  }
  if (auto error = options.fit.validate(); !error.empty()) throw FitError(error);
  if (options.threads < 0) {
    throw FitError("MultiPartOptions.threads = " + std::to_string(options.threads) + ". Violated constraint: threads >= 0");
  }
  const auto& origins = options.fit.sensor_origins;
  if (!origins.empty() && origins.size() != points.size()) {
    throw FitError("fit_parts: MultiPartOptions.fit.sensor_origins has " + std::to_string(origins.size()) + " entries for " +
                   std::to_string(points.size()) + " points. Violated constraint: empty, or one per point of the whole set");
  }
  std::map<int, std::vector<Eigen::Vector3d>> groups, group_origins;
  for (std::size_t i = 0; i < points.size(); ++i) {
    groups[labels[i]].push_back(points[i]);
    if (!origins.empty()) group_origins[labels[i]].push_back(origins[i]);
  }

  MultiPartResult result;
  std::vector<std::pair<int, const std::vector<Eigen::Vector3d>*>> work;
  for (const auto& [label, pts] : groups) {
    if (pts.size() < std::max<std::size_t>(options.min_points, 11)) {
      result.dropped.push_back({label, pts.size(), "fewer than min_points (" + std::to_string(options.min_points) + ")"});
    } else {
      work.emplace_back(label, &pts);
    }
  }
  // Largest parts first so the threads finish together.
  std::sort(work.begin(), work.end(), [](const auto& a, const auto& b) { return a.second->size() > b.second->size(); });
  std::vector<std::optional<FitResult>> fits(work.size());
  std::vector<std::string> errors(work.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < work.size(); i = next++) {
      try {
        FitOptions part_options = options.fit;
        if (!origins.empty()) part_options.sensor_origins = group_origins.at(work[i].first);
        fits[i] = fit_superquadric(*work[i].second, part_options);
      } catch (const FitError& e) {
        errors[i] = e.what();  // e.g. a label whose points are all collinear
      }
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n_threads = std::min<std::size_t>(options.threads > 0 ? options.threads : hw, std::max<std::size_t>(1, work.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < n_threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < work.size(); ++i) {
    if (fits[i]) result.fitted.push_back({work[i].first, *fits[i]});
    else result.dropped.push_back({work[i].first, work[i].second->size(), errors[i]});
  }
  std::sort(result.fitted.begin(), result.fitted.end(), [](const auto& a, const auto& b) { return a.label < b.label; });
  std::sort(result.dropped.begin(), result.dropped.end(), [](const auto& a, const auto& b) { return a.label < b.label; });
  result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace sfc::superquadric
