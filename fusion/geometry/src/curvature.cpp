#include "sfc/geometry/curvature.hpp"

#include "sfc/geometry/normals.hpp"
#include "sfc/geometry/vertex_adjacency.hpp"

#include <Eigen/Dense>

#include <stdexcept>

namespace sfc::geometry {

std::string CurvatureOptions::check() const {
  if (rings < 1 || rings > 4) return "rings = " + std::to_string(rings) + ". Violated constraint: 1 <= rings <= 4";
  return {};
}

float Curvature::normal_curvature(int v, const Eigen::Vector3f& t) const {
  const float c = t.dot(d1[v]), s = t.dot(d2[v]);
  const float len_sq = c * c + s * s;
  if (len_sq <= 0.f) return 0.5f * (k1[v] + k2[v]);
  return (k1[v] * c * c + k2[v] * s * s) / len_sq;
}

Curvature compute_curvature(const TriangleMesh& mesh, const CurvatureOptions& options) {
  return compute_curvature(mesh, VertexAdjacency(mesh), options);
}

Curvature compute_curvature(const TriangleMesh& mesh, const VertexAdjacency& adj, const CurvatureOptions& options) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("compute_curvature: " + e);
  if (!mesh.is_consistent()) throw std::invalid_argument("compute_curvature: mesh is inconsistent (attribute sizes or indices)");

  std::vector<Eigen::Vector3f> normals = mesh.normals;
  if (normals.empty()) {
    TriangleMesh copy;
    copy.vertices = mesh.vertices;
    copy.triangles = mesh.triangles;
    compute_vertex_normals(copy);
    normals = std::move(copy.normals);
  }

  const int n = static_cast<int>(mesh.vertices.size());
  if (adj.vertex_count() != n) throw std::invalid_argument("compute_curvature: adjacency of another mesh");
  Curvature out;
  out.k1.assign(n, 0.f), out.k2.assign(n, 0.f);
  out.d1.assign(n, Eigen::Vector3f::UnitX()), out.d2.assign(n, Eigen::Vector3f::UnitY());
  out.estimated.assign(n, 0);

  std::vector<int> stamp(n, -1);
  std::vector<int> ring, next;
  ring.reserve(64), next.reserve(64);
  std::vector<int> gathered;
  gathered.reserve(128);

  for (int v = 0; v < n; ++v) {
    const Eigen::Vector3f nv = normals[v];
    if (nv.squaredNorm() < 0.5f) continue;
    // k-ring by breadth-first layers, marked with a per-vertex stamp to avoid clearing.
    gathered.clear();
    ring.assign(1, v);
    stamp[v] = v;
    for (int depth = 0; depth < options.rings; ++depth) {
      next.clear();
      for (int u : ring)
        for (int w : adj.neighbours(u))
          if (stamp[w] != v) {
            stamp[w] = v;
            next.push_back(w);
            gathered.push_back(w);
          }
      ring.swap(next);
    }
    if (gathered.size() < 5) continue;

    // Tangent frame (t1, t2, n).
    const Eigen::Vector3f helper = std::abs(nv.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
    const Eigen::Vector3f t1 = nv.cross(helper).normalized();
    const Eigen::Vector3f t2 = nv.cross(t1);

    double scale_sq = 0;
    for (int w : gathered) scale_sq += (mesh.vertices[w] - mesh.vertices[v]).squaredNorm();
    // Work in units of the neighbourhood size so the normal equations stay well conditioned.
    const double inv_scale = 1.0 / std::sqrt(scale_sq / static_cast<double>(gathered.size()));
    // Normal equations of z = a x^2 + b xy + c y^2 + d x + e y, accumulated by hand: the moments
    // are shared between entries, and this loop is most of the cost of a 512 x 512 scan.
    double x4 = 0, x3y = 0, x2y2 = 0, xy3 = 0, y4 = 0, x3 = 0, x2y = 0, xy2 = 0, y3 = 0, x2 = 0, xy = 0, y2 = 0;
    double zx2 = 0, zxy = 0, zy2 = 0, zx = 0, zy = 0;
    for (int w : gathered) {
      const Eigen::Vector3f p = mesh.vertices[w] - mesh.vertices[v];
      const double x = p.dot(t1) * inv_scale, y = p.dot(t2) * inv_scale, z = p.dot(nv) * inv_scale;
      const double xx = x * x, yy = y * y, xyv = x * y;
      x4 += xx * xx, x3y += xx * xyv, x2y2 += xx * yy, xy3 += xyv * yy, y4 += yy * yy;
      x3 += xx * x, x2y += xx * y, xy2 += x * yy, y3 += yy * y;
      x2 += xx, xy += xyv, y2 += yy;
      zx2 += z * xx, zxy += z * xyv, zy2 += z * yy, zx += z * x, zy += z * y;
    }
    Eigen::Matrix<double, 5, 5> ata;
    ata << x4, x3y, x2y2, x3, x2y,  //
        x3y, x2y2, xy3, x2y, xy2,    //
        x2y2, xy3, y4, xy2, y3,      //
        x3, x2y, xy2, x2, xy,        //
        x2y, xy2, y3, xy, y2;
    const Eigen::Matrix<double, 5, 1> atb(zx2, zxy, zy2, zx, zy);
    const Eigen::LLT<Eigen::Matrix<double, 5, 5>> llt(ata);
    if (llt.info() != Eigen::Success) continue;
    const auto pivots = llt.matrixLLT().diagonal();
    if (pivots.minCoeff() < 1e-6 * pivots.maxCoeff()) continue;  // neighbours on a line: no surface
    const Eigen::Matrix<double, 5, 1> c = llt.solve(atb);
    if (!c.allFinite()) continue;
    // Back to metric units: second derivatives scale with inv_scale.
    const double a = c[0] * inv_scale, b = c[1] * inv_scale, cc = c[2] * inv_scale, d = c[3], e = c[4];

    // Shape operator S = I^-1 II of the patch. Its normal is +z; the surface bending away from
    // it (L < 0) is convex, so curvatures are the negated eigenvalues of S.
    const double E = 1 + d * d, F = d * e, G = 1 + e * e;
    const double W = std::sqrt(1 + d * d + e * e);
    const double L = 2 * a / W, M = b / W, N = 2 * cc / W;
    const double inv_det = 1.0 / (E * G - F * F);
    const double s00 = (G * L - F * M) * inv_det, s01 = (G * M - F * N) * inv_det;
    const double s10 = (E * M - F * L) * inv_det, s11 = (E * N - F * M) * inv_det;
    const double half_trace = 0.5 * (s00 + s11);
    const double disc = std::sqrt(std::max(0.0, 0.25 * (s00 - s11) * (s00 - s11) + s01 * s10));
    const double lambda_min = half_trace - disc;  // -> k1 = -lambda_min, the larger curvature
    Eigen::Vector2d u(s01, lambda_min - s00);
    if (u.squaredNorm() < 1e-24) u = Eigen::Vector2d(lambda_min - s11, s10);
    if (u.squaredNorm() < 1e-24) u = Eigen::Vector2d(1, 0);  // umbilic: any direction
    const Eigen::Vector2d k(-lambda_min, -(half_trace + disc));
    const auto to_3d = [&](const Eigen::Vector2d& uv) {
      Eigen::Vector3f t = static_cast<float>(uv[0]) * (t1 + static_cast<float>(d) * nv) +
                          static_cast<float>(uv[1]) * (t2 + static_cast<float>(e) * nv);
      t -= t.dot(nv) * nv;
      return Eigen::Vector3f(t.normalized());
    };
    out.k1[v] = static_cast<float>(k[0]);
    out.k2[v] = static_cast<float>(k[1]);
    out.d1[v] = to_3d(u);
    out.d2[v] = nv.cross(out.d1[v]);
    out.estimated[v] = 1;
  }
  return out;
}

}  // namespace sfc::geometry
