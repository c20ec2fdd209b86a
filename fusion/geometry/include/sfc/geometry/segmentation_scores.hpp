// Scoring a segmentation against ground truth: the measures of Hoover et al. (1996, "An
// experimental comparison of range image segmentation algorithms") at a tolerance T, and the Rand
// index. Labels are per element (vertex or pixel); negative labels are "no region" (unlabeled
// ground truth, noise in the machine segmentation) and belong to no region.
//
//   auto s = sfc::geometry::hoover_measures(truth, seg.vertex_labels, 0.8);
//   // s.correct, s.over, s.under, s.missed, s.noise; s.correct_pairs lists (truth, machine)
//   double r = sfc::geometry::rand_index(truth, seg.vertex_labels);
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace sfc::geometry {

struct HooverScores {
  int correct = 0;  // one-to-one: overlap >= T of both regions
  int over = 0;     // ground-truth regions split into >= 2 machine regions
  int under = 0;    // machine regions covering >= 2 ground-truth regions
  int missed = 0;   // ground-truth regions in none of the above
  int noise = 0;    // machine regions in none of the above
  int truth_regions = 0, machine_regions = 0;
  std::vector<std::pair<int, int>> correct_pairs;  // (truth label, machine label)

  bool is_correctly_detected(int truth_label) const;
  std::string summary() const;  // "correct 4, over 0, under 1, missed 0, noise 2 (of 5 true, 7 found)"
};

// Throws std::invalid_argument when the label vectors differ in size or T is outside (0.5, 1].
HooverScores hoover_measures(const std::vector<int>& truth, const std::vector<int>& machine, double tolerance = 0.8);

// Fraction of element pairs on which both labelings agree (same region in both, or different in
// both); negative labels count as one more region. 1 is identical up to renaming.
double rand_index(const std::vector<int>& a, const std::vector<int>& b);

}  // namespace sfc::geometry
