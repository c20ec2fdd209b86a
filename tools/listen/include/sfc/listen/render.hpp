// A picture of a report for an analyst who would rather look than read: the whole model, the
// parts' meshes flat-shaded in their part colours and the unexplained points, seen from below as
// the scanner sees the vehicle (orthographic, tilted 20 degrees about the x axis, the vehicle's
// long axis, so that x runs across the picture and heights show; fitted to the scene),
// rasterised with a z-buffer and written as PNG (libpng).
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
  int width = 1200;   // a vehicle is about 2.5 times as long as it is wide
  int height = 600;
  // Direction the camera looks along, in the report's frame (need not be normalised): up, from
  // below, 20 degrees off the vertical towards +y.
  std::array<double, 3> view_direction{0.0, 0.342, 0.940};
  int point_size = 3;   // pixels
  // Points are drawn this much nearer than they are (m), so that a point on a part's surface, or
  // within its residual behind it, is not hidden by that surface.
  double point_depth_bias = 0.005;
};

inline constexpr std::array<std::uint8_t, 3> kBackground = {28, 30, 36};

Image render(const Reconstruction& scene, const RenderOptions& options = {});

// Throws std::runtime_error naming the file when it cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace sfc::listen
