// Synthetic multi-view range scans written as real files: a tri-axial ellipsoid with bumps (the ground truth)
// seen by an orthographic scanner looking along -z from +z (the Stanford/Cyberware convention), one
// range_grid PLY per view and a Stanford .conf with every view's pose, as the real repository ships
// them. The tools' test reads them through the executables; `test_mesh_tools --write-views DIR`
// writes them for the benchmark's smoke run.
#pragma once

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace sfc::mesh_cli::testing {

// A tri-axial ellipsoid with spheres on it (bumps that registration can hold on to: a bare
// ellipsoid's partial views slide over each other).
struct Ellipsoid {
  Eigen::Vector3d radii{0.05, 0.035, 0.025};  // metres, centred at the world origin
  struct Sphere {
    Eigen::Vector3d centre;
    double radius;
  };
  // Centres on the ellipsoid's surface, radius 6 to 9 mm, spread around it.
  std::vector<Sphere> bumps = {{surface_point(0.3, 0.2), 0.009}, {surface_point(1.4, -0.5), 0.007},
                               {surface_point(2.6, 0.6), 0.008}, {surface_point(3.7, -0.2), 0.006},
                               {surface_point(4.8, 0.4), 0.0085}, {surface_point(5.6, -0.8), 0.007},
                               {surface_point(0.0, 1.3), 0.008},  {surface_point(2.0, -1.3), 0.0075}};

  Eigen::Vector3d surface_point(double longitude, double latitude) const {
    return Eigen::Vector3d(std::cos(latitude) * std::cos(longitude), std::sin(latitude), std::cos(latitude) * std::sin(longitude))
        .cwiseProduct(radii);
  }
  // Ellipsoid part: first-order distance |F| / |grad F| with F = (sum (x_i / r_i)^2 - 1) / 2, exact
  // on the surface and within O(d^2 / r) near it, which is where the tests look.
  double ellipsoid_distance(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = p.cwiseQuotient(radii);
    return std::abs(0.5 * (q.squaredNorm() - 1)) / q.cwiseQuotient(radii).norm();
  }
  // Strictly inside a primitive other than `skip` (-1: the ellipsoid, i: bump i).
  bool inside_other(const Eigen::Vector3d& p, int skip) const {
    if (skip != -1 && p.cwiseQuotient(radii).squaredNorm() < 1 - 1e-9) return true;
    for (std::size_t i = 0; i < bumps.size(); ++i)
      if (static_cast<int>(i) != skip && (p - bumps[i].centre).norm() < bumps[i].radius * (1 - 1e-9)) return true;
    return false;
  }
  // Distance to the nearest of the primitives' surfaces: the union's surface for a point on or
  // near it outside the others.
  double distance(const Eigen::Vector3d& p) const {
    double d = ellipsoid_distance(p);
    for (const auto& b : bumps) d = std::min(d, std::abs((p - b.centre).norm() - b.radius));
    return d;
  }
  // The first hit of the ray o + t d (|d| = 1) on the union, if any.
  std::optional<double> hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    std::optional<double> best;
    auto keep = [&](double a, double b, double c) {
      const double disc = b * b - 4 * a * c;
      if (disc < 0) return;
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      if (t > 0 && (!best || t < *best)) best = t;
    };
    const Eigen::Vector3d os = o.cwiseQuotient(radii), ds = d.cwiseQuotient(radii);
    keep(ds.squaredNorm(), 2 * os.dot(ds), os.squaredNorm() - 1);
    for (const auto& b : bumps) keep(1, 2 * (o - b.centre).dot(d), (o - b.centre).squaredNorm() - b.radius * b.radius);
    return best;
  }
  // Points spread over the union's surface: a Fibonacci lattice on each primitive, less what lies
  // inside another.
  std::vector<Eigen::Vector3d> samples(int n) const {
    std::vector<Eigen::Vector3d> out;
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    auto lattice = [&](int count, int primitive, const Eigen::Vector3d& centre, const Eigen::Vector3d& scale) {
      for (int i = 0; i < count; ++i) {
        const double z = 1 - 2 * (i + 0.5) / count, r = std::sqrt(1 - z * z), phi = golden * i;
        const Eigen::Vector3d p = centre + Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z).cwiseProduct(scale);
        if (!inside_other(p, primitive)) out.push_back(p);
      }
    };
    lattice(n, -1, Eigen::Vector3d::Zero(), radii);
    for (std::size_t i = 0; i < bumps.size(); ++i)
      lattice(n / 20, static_cast<int>(i), bumps[i].centre, Eigen::Vector3d::Constant(bumps[i].radius));
    return out;
  }
};

struct View {
  std::string name;
  Eigen::Isometry3d pose;  // scan frame -> world
};

// Six views around the y axis, alternately tilted up and down so the poles are seen too.
inline std::vector<View> ring_of_views() {
  std::vector<View> views;
  for (int k = 0; k < 6; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(k * std::numbers::pi / 3, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd((k % 2 ? 1 : -1) * 0.6, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    pose.translation() = Eigen::Vector3d(0.004 * k, -0.003 * k, 0.002);
    views.push_back({"view" + std::to_string(k), pose});
  }
  return views;
}

struct Grid {
  int width = 0, height = 0;
  std::vector<std::optional<Eigen::Vector3f>> cells;  // scan frame, row-major
};

// Orthographic scan along -z: pixel (c, r) is the ray through (x0 + c h, y0 + r h, +1 m) of the
// scan frame. Range noise sigma along the ray (deterministic for a seed).
inline Grid scan(const Ellipsoid& e, const View& v, double pixel, double sigma, unsigned seed) {
  Grid g;
  double reach = e.radii.maxCoeff();
  for (const auto& b : e.bumps) reach = std::max(reach, b.centre.norm() + b.radius);
  const double half = 1.05 * reach;
  g.width = g.height = static_cast<int>(std::ceil(2 * half / pixel));
  g.cells.resize(static_cast<std::size_t>(g.width) * g.height);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  const Eigen::Vector3d d = v.pose.linear() * Eigen::Vector3d(0, 0, -1);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const Eigen::Vector3d local(-half + (c + 0.5) * pixel, -half + (r + 0.5) * pixel, 1.0);
      const auto t = e.hit(v.pose * local, d);
      if (!t) continue;
      g.cells[static_cast<std::size_t>(r) * g.width + c] = Eigen::Vector3f(
          static_cast<float>(local.x()), static_cast<float>(local.y()), static_cast<float>(1.0 - *t + noise(rng)));
    }
  return g;
}

// A Cyberware-style organized PLY: obj_info num_cols/num_rows, is_cyberware_data 1, vertices,
// then one range_grid entry per cell (0, or 1 and the vertex index).
inline void write_range_grid_ply(const std::filesystem::path& file, const Grid& g, bool binary) {
  std::size_t n = 0;
  for (const auto& c : g.cells) n += c.has_value();
  std::ofstream out(file, std::ios::binary);
  out.precision(9);
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nobj_info is_cyberware_data 1\n"
      << "obj_info num_cols " << g.width << "\nobj_info num_rows " << g.height << "\nelement vertex " << n
      << "\nproperty float x\nproperty float y\nproperty float z\nelement range_grid " << g.cells.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](auto value) {
    static_assert(std::endian::native == std::endian::little, "the writer assumes a little-endian host");
    out.write(reinterpret_cast<const char*>(&value), sizeof value);
  };
  for (const auto& c : g.cells) {
    if (!c) continue;
    if (binary) put(c->x()), put(c->y()), put(c->z());
    else out << c->x() << " " << c->y() << " " << c->z() << "\n";
  }
  std::int32_t index = 0;
  for (const auto& c : g.cells) {
    if (binary) {
      put(static_cast<std::uint8_t>(c ? 1 : 0));
      if (c) put(index++);
    } else {
      out << (c ? "1 " + std::to_string(index++) : std::string("0")) << "\n";
    }
  }
}

// Stanford .conf: "bmesh FILE tx ty tz qx qy qz qw" with p_world = R(q)^T p + t.
inline std::string conf_line(const std::string& file, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(Eigen::Matrix3d(pose.linear().transpose()));
  char buf[256];
  std::snprintf(buf, sizeof buf, "bmesh %s %.10g %.10g %.10g %.12g %.12g %.12g %.12g\n", file.c_str(), pose.translation().x(),
                pose.translation().y(), pose.translation().z(), q.x(), q.y(), q.z(), q.w());
  return buf;
}

// Every view as DIR/viewK.ply (view 0 ascii, the others binary) and DIR/views.conf.
inline void write_views(const std::filesystem::path& dir, const Ellipsoid& e, const std::vector<View>& views, double pixel,
                        double sigma) {
  std::filesystem::create_directories(dir);
  std::ofstream conf(dir / "views.conf");
  conf << "camera 0 0 0.5 0 0 0 1\n";
  for (std::size_t k = 0; k < views.size(); ++k) {
    write_range_grid_ply(dir / (views[k].name + ".ply"), scan(e, views[k], pixel, sigma, 7 + static_cast<unsigned>(k)), k != 0);
    conf << conf_line(views[k].name + ".ply", views[k].pose);
  }
}

}  // namespace sfc::mesh_cli::testing
