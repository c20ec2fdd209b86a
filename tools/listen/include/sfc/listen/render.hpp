// A picture of a report for an analyst who would rather look than read: the parts' meshes,
// flat-shaded in their part colours, over the unexplained points, seen from an oblique view
// (orthographic, fitted to the scene), rasterised with a z-buffer and written as PNG (libpng).
//
//   sfc::listen::Image image = sfc::listen::render(scene, {.width = 800, .height = 600});
//   sfc::listen::write_png(image, "out/ranger3d-01-42.png");
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "sfc/listen/reconstruction.hpp"

namespace sfc::listen {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;   // row-major, 3 bytes per pixel, top row first
  std::array<std::uint8_t, 3> pixel(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

struct RenderOptions {
  int width = 800;
  int height = 600;
  // Direction the camera looks along, in the report's frame (need not be normalised).
  std::array<double, 3> view_direction{-0.6, -1.0, -0.8};
  int point_size = 3;   // pixels
};

inline constexpr std::array<std::uint8_t, 3> kBackground = {28, 30, 36};

Image render(const Reconstruction& scene, const RenderOptions& options = {});

// Throws std::runtime_error naming the file when it cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace sfc::listen
