#include "sfc/listen/render.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sfc/listen/scene_files.hpp"

namespace sfc::listen {
namespace {

struct Camera {
  Eigen::Vector3d right, up, forward;
  double scale = 1.0, offset_x = 0.0, offset_y = 0.0;

  // Pixel coordinates and depth (smaller is nearer).
  Eigen::Vector3d project(const Eigen::Vector3d& p) const {
    return {offset_x + scale * p.dot(right), offset_y - scale * p.dot(up), p.dot(forward)};
  }
};

Camera fit_camera(const Reconstruction& scene, const RenderOptions& options) {
  Camera cam;
  cam.forward = Eigen::Vector3d(options.view_direction[0], options.view_direction[1], options.view_direction[2]).normalized();
  Eigen::Vector3d world_up(0, 0, 1);
  if (std::abs(cam.forward.dot(world_up)) > 0.99) world_up = Eigen::Vector3d(0, 1, 0);
  cam.right = cam.forward.cross(world_up).normalized();
  cam.up = cam.right.cross(cam.forward);

  double min_x = std::numeric_limits<double>::max(), max_x = -min_x, min_y = min_x, max_y = -min_x;
  auto extend = [&](const Eigen::Vector3d& p) {
    min_x = std::min(min_x, p.dot(cam.right));
    max_x = std::max(max_x, p.dot(cam.right));
    min_y = std::min(min_y, p.dot(cam.up));
    max_y = std::max(max_y, p.dot(cam.up));
  };
  for (const auto& part : scene.parts) for (const auto& v : part.mesh.vertices) extend(v);
  for (const auto& p : scene.unexplained_points) extend(Eigen::Vector3f(p[0], p[1], p[2]).cast<double>());
  if (min_x > max_x) return cam;   // empty scene
  const double span_x = std::max(max_x - min_x, 1e-9), span_y = std::max(max_y - min_y, 1e-9);
  // 5 % margin on each side, same scale on both axes so shapes are not distorted.
  cam.scale = 0.9 * std::min(options.width / span_x, options.height / span_y);
  cam.offset_x = 0.5 * options.width - cam.scale * 0.5 * (min_x + max_x);
  cam.offset_y = 0.5 * options.height + cam.scale * 0.5 * (min_y + max_y);
  return cam;
}

class Canvas {
 public:
  explicit Canvas(const RenderOptions& o)
      : image_{o.width, o.height, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height))},
        depth_(static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height), std::numeric_limits<double>::infinity()) {
    for (std::size_t i = 0; i < depth_.size(); ++i) std::copy(kBackground.begin(), kBackground.end(), image_.rgb.begin() + 3 * i);
  }

  void plot(int x, int y, double z, const Rgb& c) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(image_.width) + static_cast<std::size_t>(x);
    if (z >= depth_[i]) return;
    depth_[i] = z;
    std::copy(c.begin(), c.end(), image_.rgb.begin() + 3 * i);
  }

  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Rgb& colour) {
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(area) < 1e-12) return;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(image_.width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(image_.height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        plot(x, y, w0 * a.z() + w1 * b.z() + w2 * c.z(), colour);
      }
    }
  }

  Image take() { return std::move(image_); }

 private:
  Image image_;
  std::vector<double> depth_;
};

Rgb shade(const Rgb& c, double intensity) {
  Rgb out;
  for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::clamp(c[k] * intensity, 0.0, 255.0));
  return out;
}

}  // namespace

Image render(const Reconstruction& scene, const RenderOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384) {
    throw std::invalid_argument("RenderOptions: " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                                ". Violated constraint: 1 <= width, height <= 16384");
  }
  const Camera cam = fit_camera(scene, options);
  Canvas canvas(options);
  // A light over the viewer's shoulder: faces toward the camera are bright, grazing ones dark.
  const Eigen::Vector3d light = (-cam.forward + 0.5 * cam.up + 0.3 * cam.right).normalized();
  for (std::size_t p = 0; p < scene.parts.size(); ++p) {
    const auto& mesh = scene.parts[p].mesh;
    std::vector<Eigen::Vector3d> projected(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) projected[i] = cam.project(mesh.vertices[i]);
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
      const Eigen::Vector3d n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a).cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
      const double norm = n.norm();
      const double lambert = norm > 0 ? std::abs(n.dot(light)) / norm : 0.0;
      canvas.triangle(projected[static_cast<std::size_t>(t[0])], projected[static_cast<std::size_t>(t[1])],
                      projected[static_cast<std::size_t>(t[2])], shade(part_colour(p), 0.3 + 0.7 * lambert));
    }
  }
  const int half = options.point_size / 2;
  for (const auto& p : scene.unexplained_points) {
    const Eigen::Vector3d q = cam.project(Eigen::Vector3f(p[0], p[1], p[2]).cast<double>());
    const int cx = static_cast<int>(std::floor(q.x())), cy = static_cast<int>(std::floor(q.y()));
    for (int dy = -half; dy <= half; ++dy)
      for (int dx = -half; dx <= half; ++dx) canvas.plot(cx + dx, cy + dy, q.z() - options.point_depth_bias, kPointColour);
  }
  return canvas.take();
}

void write_png(const Image& image, const std::filesystem::path& path) {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error("cannot write '" + path.string() + "'");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    throw std::runtime_error("libpng failed writing '" + path.string() + "'");
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgb.data() + 3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) throw std::runtime_error("closing '" + path.string() + "' failed");
}

}  // namespace sfc::listen
