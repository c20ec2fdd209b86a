#include "sfc/vehicle/inspection_model.hpp"

#include <sfc/geometry/mesh_cleaning.hpp>
#include <sfc/geometry/normals.hpp>
#include <sfc/geometry/point_sampling.hpp>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace sfc::vehicle {
namespace {
constexpr std::size_t kRegistrationPoints = 3000;  // per image, normal-space sampled
constexpr int kNormalNeighbours = 24;              // a radius of ~2 strides: several range bins
}  // namespace

std::string InspectionOptions::check() const {
  if (auto why = integration.check(); !why.empty()) return "integration: " + why;
  if (auto why = icp.check(); !why.empty()) return "icp: " + why;
  if (registration_stride < 1)
    return "registration_stride = " + std::to_string(registration_stride) + ". Violated constraint: registration_stride >= 1";
  if (!(min_registration_overlap >= 0 && min_registration_overlap <= 1))
    return "min_registration_overlap = " + std::to_string(min_registration_overlap) +
           ". Violated constraint: 0 <= min_registration_overlap <= 1";
  if (min_component_vertices < 0)
    return "min_component_vertices = " + std::to_string(min_component_vertices) +
           ". Violated constraint: min_component_vertices >= 0";
  return {};
}

struct InspectionModel::Impl {
  InspectionOptions options;
  geometry::TsdfVolume volume;
  geometry::PointCloud anchor;  // registration target: the fused surface of the passes before this one
  std::uint32_t current = UINT32_MAX;
  std::set<std::uint32_t> passes;
  std::size_t images = 0, registered = 0;
  double rms_sum = 0;
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();

  explicit Impl(const InspectionOptions& o) : options(o), volume(o.integration) {}

  // Every stride-th valid pixel in rows and columns, with normals fitted over its neighbours:
  // wider than a pixel's own triangles, whose normals follow the range bins' terraces.
  geometry::PointCloud sample(const geometry::OrganizedGrid& grid) const {
    geometry::PointCloud cloud;
    const int stride = options.registration_stride;
    Eigen::Vector3f sensor = Eigen::Vector3f::Zero();
    for (int row = 0; row < grid.height; row += stride)
      for (int col = 0; col < grid.width; col += stride)
        if (grid.is_valid(col, row)) {
          cloud.positions.push_back(grid.at(col, row));
          sensor += grid.origin(col, row);
        }
    if (cloud.empty()) return cloud;
    sensor /= static_cast<float>(cloud.size());
    geometry::estimate_point_normals(cloud, kNormalNeighbours, sensor);
    return cloud;
  }
};

InspectionModel::InspectionModel(const InspectionOptions& options) {
  if (auto why = options.check(); !why.empty()) throw std::invalid_argument("InspectionOptions: " + why);
  impl_ = std::make_unique<Impl>(options);
}
InspectionModel::~InspectionModel() = default;
InspectionModel::InspectionModel(InspectionModel&&) noexcept = default;
InspectionModel& InspectionModel::operator=(InspectionModel&&) noexcept = default;

ImageRegistration InspectionModel::add_image(const geometry::OrganizedGrid& grid, std::uint32_t pass) {
  if (auto why = grid.check(); !why.empty()) throw std::invalid_argument("range image: " + why);
  Impl& m = *impl_;
  if (pass != m.current) {
    // A new pass registers onto the fused surface of the passes before it: averaged over them,
    // its normals are smooth where each scan's follow its range bins.
    if (m.images > 0 && m.options.register_passes) m.anchor = extract().to_point_cloud();
    m.current = pass;
  }
  m.passes.insert(pass);
  ++m.images;
  if (grid.height > 1) {
    const Eigen::Vector3f d = grid.origin(0, grid.height - 1) - grid.origin(0, 0);
    m.travel += d.cast<double>();
  }

  ImageRegistration result;
  result.pass = pass;
  const geometry::PointCloud cloud = m.sample(grid);
  const geometry::PointCloud source = geometry::normal_space_sample(cloud, kRegistrationPoints);
  if (m.options.register_passes && !m.anchor.empty() && source.size() >= 50) {
    const auto icp = geometry::register_point_to_plane(source, m.anchor, Eigen::Matrix4d::Identity(), m.options.icp);
    if (icp.converged && icp.overlap >= m.options.min_registration_overlap) {
      result.registered = true;
      result.rms = icp.rms;
      result.overlap = icp.overlap;
      result.correction = icp.transform;
      ++m.registered;
      m.rms_sum += icp.rms;
    }
  }
  m.volume.integrate(grid, result.correction);
  return result;
}

geometry::TriangleMesh InspectionModel::extract() const {
  geometry::TriangleMesh mesh = impl_->volume.extract_mesh();
  if (impl_->options.min_component_vertices > 0)
    geometry::remove_small_components(mesh, impl_->options.min_component_vertices);
  return mesh;
}

std::size_t InspectionModel::images() const { return impl_->images; }
std::size_t InspectionModel::passes() const { return impl_->passes.size(); }
std::size_t InspectionModel::images_registered() const { return impl_->registered; }
double InspectionModel::registration_rms() const {
  return impl_->registered ? impl_->rms_sum / static_cast<double>(impl_->registered) : 0.0;
}
Eigen::Vector3d InspectionModel::travel_direction() const {
  return impl_->travel.norm() > 0 ? impl_->travel.normalized() : Eigen::Vector3d::UnitX();
}

}  // namespace sfc::vehicle
