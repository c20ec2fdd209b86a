#include "sfc/geometry/segmentation_scores.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace sfc::geometry {

bool HooverScores::is_correctly_detected(int truth_label) const {
  return std::any_of(correct_pairs.begin(), correct_pairs.end(), [&](const auto& p) { return p.first == truth_label; });
}

std::string HooverScores::summary() const {
  return "correct " + std::to_string(correct) + ", over " + std::to_string(over) + ", under " + std::to_string(under) +
         ", missed " + std::to_string(missed) + ", noise " + std::to_string(noise) + " (of " +
         std::to_string(truth_regions) + " true, " + std::to_string(machine_regions) + " found)";
}

HooverScores hoover_measures(const std::vector<int>& truth, const std::vector<int>& machine, double T) {
  if (truth.size() != machine.size())
    throw std::invalid_argument("hoover_measures: truth has " + std::to_string(truth.size()) + " labels, machine " +
                                std::to_string(machine.size()) + ". Violated constraint: equal sizes");
  if (!(T > 0.5 && T <= 1.0))
    throw std::invalid_argument("hoover_measures: tolerance = " + std::to_string(T) + ". Violated constraint: 0.5 < T <= 1");
  std::map<int, long> truth_size, machine_size;
  std::map<std::pair<int, int>, long> overlap;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] >= 0) ++truth_size[truth[i]];
    if (machine[i] >= 0) ++machine_size[machine[i]];
    if (truth[i] >= 0 && machine[i] >= 0) ++overlap[{truth[i], machine[i]}];
  }
  HooverScores s;
  s.truth_regions = static_cast<int>(truth_size.size());
  s.machine_regions = static_cast<int>(machine_size.size());
  std::map<int, bool> truth_used, machine_used;

  for (const auto& [pair, o] : overlap) {
    const auto [t, m] = pair;
    if (o >= T * truth_size[t] && o >= T * machine_size[m]) {
      s.correct_pairs.emplace_back(t, m);
      truth_used[t] = machine_used[m] = true;
    }
  }
  s.correct = static_cast<int>(s.correct_pairs.size());
  // Over-segmentation: a true region made of machine regions that each lie (>= T) inside it.
  for (const auto& [t, t_size] : truth_size) {
    if (truth_used[t]) continue;
    long sum = 0;
    std::vector<int> parts;
    for (const auto& [pair, o] : overlap)
      if (pair.first == t && !machine_used[pair.second] && o >= T * machine_size[pair.second]) {
        sum += o;
        parts.push_back(pair.second);
      }
    if (parts.size() >= 2 && sum >= T * t_size) {
      ++s.over;
      truth_used[t] = true;
      for (int m : parts) machine_used[m] = true;
    }
  }
  // Under-segmentation: a machine region made of true regions that each lie (>= T) inside it.
  for (const auto& [m, m_size] : machine_size) {
    if (machine_used[m]) continue;
    long sum = 0;
    std::vector<int> parts;
    for (const auto& [pair, o] : overlap)
      if (pair.second == m && !truth_used[pair.first] && o >= T * truth_size[pair.first]) {
        sum += o;
        parts.push_back(pair.first);
      }
    if (parts.size() >= 2 && sum >= T * m_size) {
      ++s.under;
      machine_used[m] = true;
      for (int t : parts) truth_used[t] = true;
    }
  }
  for (const auto& [t, size] : truth_size)
    if (!truth_used[t]) ++s.missed;
  for (const auto& [m, size] : machine_size)
    if (!machine_used[m]) ++s.noise;
  return s;
}

double rand_index(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("rand_index: the labelings have " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " elements. Violated constraint: equal sizes");
  const double n = static_cast<double>(a.size());
  if (a.size() < 2) return 1.0;
  std::unordered_map<long long, long> joint;
  std::unordered_map<int, long> ca, cb;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int la = a[i] < 0 ? -1 : a[i], lb = b[i] < 0 ? -1 : b[i];
    ++ca[la], ++cb[lb];
    ++joint[(static_cast<long long>(la) << 32) ^ static_cast<long long>(static_cast<unsigned>(lb))];
  }
  const auto pairs = [](double c) { return c * (c - 1) / 2; };
  double sum_joint = 0, sum_a = 0, sum_b = 0;
  for (const auto& [k, c] : joint) sum_joint += pairs(static_cast<double>(c));
  for (const auto& [k, c] : ca) sum_a += pairs(static_cast<double>(c));
  for (const auto& [k, c] : cb) sum_b += pairs(static_cast<double>(c));
  const double total = pairs(n);
  // Agreements: pairs together in both, plus pairs apart in both.
  return (total + 2 * sum_joint - sum_a - sum_b) / total;
}

}  // namespace sfc::geometry
