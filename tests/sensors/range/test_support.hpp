// Helpers shared by the range tests: a scratch directory and a plausible calibration.
#pragma once

#include <sfc/range/calibration.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <string>

namespace sfc::range::testing {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("sfc-range-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A fan of `columns` rays over 90 degrees, range linear in bin from 0.1 to 0.6 m.
inline Calibration fan_calibration(int columns, int bins) {
  std::vector<Eigen::Vector2f> table(static_cast<std::size_t>(columns) * bins);
  for (int c = 0; c < columns; ++c)
    for (int b = 0; b < bins; ++b) {
      const double phi = (c + 0.5) / columns * std::numbers::pi / 2 - std::numbers::pi / 4;
      const double r = 0.1 + 0.5 * b / (bins - 1);
      table[static_cast<std::size_t>(c) * bins + b] = Eigen::Vector2f(float(r * std::sin(phi)), float(r * std::cos(phi)));
    }
  return Calibration::lookup_table(columns, bins, 1, std::move(table));
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::trunc) << text;
}

}  // namespace sfc::range::testing
