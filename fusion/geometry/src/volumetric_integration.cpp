#include "sfc/geometry/volumetric_integration.hpp"

#include "sfc/geometry/normals.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace sfc::geometry {

std::string IntegrationOptions::check() const {
  if (!(voxel_size > 0.f)) return "voxel_size = " + std::to_string(voxel_size) + ". Violated constraint: voxel_size > 0";
  if (!(truncation >= 0.f)) return "truncation = " + std::to_string(truncation) + ". Violated constraint: truncation >= 0";
  if (truncation > 0.f && truncation < voxel_size)
    return "truncation = " + std::to_string(truncation) + ". Violated constraint: truncation >= voxel_size (" +
           std::to_string(voxel_size) + ") or 0 for the default";
  if (!(min_weight > 0.f)) return "min_weight = " + std::to_string(min_weight) + ". Violated constraint: min_weight > 0";
  return {};
}

namespace {

constexpr int kBlockBits = 3;
constexpr int kBlockSide = 1 << kBlockBits;
constexpr int kBlockMask = kBlockSide - 1;

struct Voxel {
  float sdf = 0.f;     // truncated signed distance / truncation, in [-1, 1]
  float weight = 0.f;
};
using Block = std::array<Voxel, kBlockSide * kBlockSide * kBlockSide>;

std::uint64_t pack(int x, int y, int z) {
  constexpr std::uint64_t mask = (1u << 21) - 1;
  return ((static_cast<std::uint64_t>(x) & mask) << 42) | ((static_cast<std::uint64_t>(y) & mask) << 21) |
         (static_cast<std::uint64_t>(z) & mask);
}

int local_index(int x, int y, int z) {
  return ((x & kBlockMask) << (2 * kBlockBits)) | ((y & kBlockMask) << kBlockBits) | (z & kBlockMask);
}

}  // namespace

struct TsdfVolume::Impl {
  IntegrationOptions options;
  float truncation = 0.f;
  std::unordered_map<std::uint64_t, int> block_of;
  std::vector<Block> blocks;
  std::vector<std::array<int, 3>> block_coords;
  std::size_t rays = 0;

  Block& block_at(int bx, int by, int bz) {
    const auto [it, inserted] = block_of.emplace(pack(bx, by, bz), static_cast<int>(blocks.size()));
    if (inserted) {
      blocks.emplace_back();
      block_coords.push_back({bx, by, bz});
    }
    return blocks[it->second];
  }
  const Voxel* find(int x, int y, int z) const {
    const auto it = block_of.find(pack(x >> kBlockBits, y >> kBlockBits, z >> kBlockBits));
    return it == block_of.end() ? nullptr : &blocks[it->second][local_index(x, y, z)];
  }

  void integrate_ray(const Eigen::Vector3f& origin, const Eigen::Vector3f& point) {
    const Eigen::Vector3f ray = point - origin;
    const float range = ray.norm();
    if (!(range > 0.f)) return;
    const Eigen::Vector3f dir = ray / range;
    const float inv_vs = 1.f / options.voxel_size;
    // Voxel centres sit at integer coordinates; DDA on the grid shifted by half a voxel.
    const float t0 = std::max(0.f, range - truncation), t1 = range + truncation;
    const Eigen::Vector3f start = (origin + t0 * dir) * inv_vs + Eigen::Vector3f::Constant(0.5f);
    Eigen::Vector3i cell(static_cast<int>(std::floor(start.x())), static_cast<int>(std::floor(start.y())),
                         static_cast<int>(std::floor(start.z())));
    Eigen::Vector3i step;
    Eigen::Vector3f t_max, t_delta;
    for (int a = 0; a < 3; ++a) {
      const float d = dir[a];
      step[a] = d > 0 ? 1 : -1;
      const float boundary = d > 0 ? static_cast<float>(cell[a] + 1) : static_cast<float>(cell[a]);
      t_delta[a] = d != 0.f ? options.voxel_size / std::abs(d) : std::numeric_limits<float>::infinity();
      t_max[a] = d != 0.f ? t0 + (boundary - start[a]) * options.voxel_size / d : std::numeric_limits<float>::infinity();
    }
    Block* block = nullptr;
    Eigen::Vector3i block_id(INT32_MIN, INT32_MIN, INT32_MIN);
    const float inv_trunc = 1.f / truncation;
    for (int guard = 0; guard < 100000; ++guard) {
      const Eigen::Vector3i b(cell.x() >> kBlockBits, cell.y() >> kBlockBits, cell.z() >> kBlockBits);
      if (b != block_id) {
        block = &block_at(b.x(), b.y(), b.z());
        block_id = b;
      }
      const Eigen::Vector3f centre = cell.cast<float>() * options.voxel_size;
      const float s = (point - centre).dot(dir);  // positive in front of the surface
      if (s >= -truncation && s <= truncation) {
        Voxel& v = (*block)[local_index(cell.x(), cell.y(), cell.z())];
        const float w = 1.f;
        v.sdf = (v.sdf * v.weight + s * inv_trunc * w) / (v.weight + w);
        v.weight += w;
      }
      int a = 0;
      if (t_max[1] < t_max[a]) a = 1;
      if (t_max[2] < t_max[a]) a = 2;
      if (t_max[a] > t1) break;
      cell[a] += step[a];
      t_max[a] += t_delta[a];
    }
    ++rays;
  }
};

TsdfVolume::TsdfVolume(const IntegrationOptions& options) : impl_(std::make_unique<Impl>()) {
  if (const std::string e = options.check(); !e.empty()) throw std::invalid_argument("TsdfVolume: " + e);
  impl_->options = options;
  impl_->truncation = options.truncation > 0.f ? options.truncation : 3.f * options.voxel_size;
}
TsdfVolume::~TsdfVolume() = default;
TsdfVolume::TsdfVolume(TsdfVolume&&) noexcept = default;
TsdfVolume& TsdfVolume::operator=(TsdfVolume&&) noexcept = default;

std::size_t TsdfVolume::block_count() const { return impl_->blocks.size(); }
std::size_t TsdfVolume::rays_integrated() const { return impl_->rays; }

void TsdfVolume::integrate(const OrganizedGrid& grid, const Eigen::Matrix4d& pose) {
  if (const std::string e = grid.check(); !e.empty()) throw std::invalid_argument("TsdfVolume::integrate: " + e);
  const Eigen::Matrix3f R = pose.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = pose.topRightCorner<3, 1>().cast<float>();
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c) {
      if (!grid.is_valid(c, r)) continue;
      impl_->integrate_ray(R * grid.origin(c, r) + t, R * grid.at(c, r) + t);
    }
}

TriangleMesh TsdfVolume::extract_mesh() const {
  const Impl& im = *impl_;
  const float vs = im.options.voxel_size;
  const float min_w = im.options.min_weight;
  TriangleMesh mesh;
  std::unordered_map<std::uint64_t, int> vertex_of_cell;
  vertex_of_cell.reserve(im.blocks.size() * 64);

  const auto value = [&](int x, int y, int z, float& sdf) {
    const Voxel* v = im.find(x, y, z);
    if (!v || v->weight < min_w) return false;
    sdf = v->sdf;
    return true;
  };
  static constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static constexpr int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

  // 1. One vertex per cell (corner voxel = cell id) whose observed corners change sign.
  for (std::size_t b = 0; b < im.blocks.size(); ++b) {
    const auto& bc = im.block_coords[b];
    for (int lx = 0; lx < kBlockSide; ++lx)
      for (int ly = 0; ly < kBlockSide; ++ly)
        for (int lz = 0; lz < kBlockSide; ++lz) {
          const int x = (bc[0] << kBlockBits) + lx, y = (bc[1] << kBlockBits) + ly, z = (bc[2] << kBlockBits) + lz;
          if (im.blocks[b][local_index(x, y, z)].weight < min_w) continue;
          float s[8];
          bool ok = true, neg = false, pos = false;
          for (int k = 0; k < 8 && ok; ++k) {
            ok = value(x + kCorner[k][0], y + kCorner[k][1], z + kCorner[k][2], s[k]);
            if (ok) (s[k] < 0.f ? neg : pos) = true;
          }
          if (!ok || !neg || !pos) continue;
          Eigen::Vector3f sum = Eigen::Vector3f::Zero();
          int crossings = 0;
          for (const auto& e : kEdge) {
            const float a = s[e[0]], c = s[e[1]];
            if ((a < 0.f) == (c < 0.f)) continue;
            const float t = a / (a - c);
            Eigen::Vector3f pa(kCorner[e[0]][0], kCorner[e[0]][1], kCorner[e[0]][2]);
            Eigen::Vector3f pc(kCorner[e[1]][0], kCorner[e[1]][1], kCorner[e[1]][2]);
            sum += pa + t * (pc - pa);
            ++crossings;
          }
          vertex_of_cell.emplace(pack(x, y, z), static_cast<int>(mesh.vertices.size()));
          mesh.vertices.push_back((Eigen::Vector3f(x, y, z) + sum / static_cast<float>(crossings)) * vs);
        }
  }

  // 2. One quad per sign-changing voxel edge whose four surrounding cells have vertices.
  const auto cell_vertex = [&](int x, int y, int z) {
    const auto it = vertex_of_cell.find(pack(x, y, z));
    return it == vertex_of_cell.end() ? -1 : it->second;
  };
  static constexpr int kAround[3][4][3] = {
      {{0, 0, 0}, {0, -1, 0}, {0, -1, -1}, {0, 0, -1}},   // x edges: cells in the (y, z) plane, ccw about +x
      {{0, 0, 0}, {0, 0, -1}, {-1, 0, -1}, {-1, 0, 0}},   // y edges: (z, x) plane, ccw about +y
      {{0, 0, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}}};  // z edges: (x, y) plane, ccw about +z
  for (std::size_t b = 0; b < im.blocks.size(); ++b) {
    const auto& bc = im.block_coords[b];
    for (int lx = 0; lx < kBlockSide; ++lx)
      for (int ly = 0; ly < kBlockSide; ++ly)
        for (int lz = 0; lz < kBlockSide; ++lz) {
          const int x = (bc[0] << kBlockBits) + lx, y = (bc[1] << kBlockBits) + ly, z = (bc[2] << kBlockBits) + lz;
          const Voxel& v0 = im.blocks[b][local_index(x, y, z)];
          if (v0.weight < min_w) continue;
          for (int axis = 0; axis < 3; ++axis) {
            float s1;
            if (!value(x + (axis == 0), y + (axis == 1), z + (axis == 2), s1)) continue;
            if ((v0.sdf < 0.f) == (s1 < 0.f)) continue;
            int q[4];
            bool ok = true;
            for (int k = 0; k < 4 && ok; ++k) {
              q[k] = cell_vertex(x + kAround[axis][k][0], y + kAround[axis][k][1], z + kAround[axis][k][2]);
              ok = q[k] >= 0;
            }
            if (!ok) continue;
            // Normals point to the positive (sensor) side.
            if (s1 >= 0.f) {
              mesh.triangles.push_back({q[0], q[1], q[2]});
              mesh.triangles.push_back({q[0], q[2], q[3]});
            } else {
              mesh.triangles.push_back({q[0], q[2], q[1]});
              mesh.triangles.push_back({q[0], q[3], q[2]});
            }
          }
        }
  }
  // Cells whose edges all lead to unobserved voxels keep no quad; drop their lone vertices.
  std::vector<std::uint8_t> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[v] = 1;
  std::vector<int> remap(mesh.vertices.size(), -1);
  int next = 0;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) remap[v] = next, mesh.vertices[next++] = mesh.vertices[v];
  mesh.vertices.resize(next);
  for (auto& t : mesh.triangles)
    for (int& v : t) v = remap[v];
  compute_vertex_normals(mesh);
  return mesh;
}

TriangleMesh integrate_passes(const std::vector<OrganizedGrid>& passes, const std::vector<Eigen::Matrix4d>& poses,
                              const IntegrationOptions& options,
                              const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!poses.empty() && poses.size() != passes.size())
    throw std::invalid_argument("integrate_passes: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(passes.size()) + " passes; valid: one pose per pass, or none");
  TsdfVolume volume(options);
  for (std::size_t i = 0; i < passes.size(); ++i) {
    volume.integrate(passes[i], poses.empty() ? Eigen::Matrix4d::Identity() : poses[i]);
    if (progress) progress(i + 1, passes.size());
  }
  return volume.extract_mesh();
}

}  // namespace sfc::geometry
