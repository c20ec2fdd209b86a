#include "sfc/listen/reconstruction.hpp"

#include <string>

#include "sfc/idl/c_conversion.hpp"

namespace sfc::listen {

namespace {

compress::QuantizationTable table_of(const idl::SuperquadricReport& report) {
  compress::QuantizationTable table;
  table.origin = report.quantization.origin;
  table.step = report.quantization.step;
  return table;
}

std::string where(const idl::SuperquadricReport& report) {
  return "SuperquadricReport '" + report.brick_id + "' #" + std::to_string(report.sequence_number);
}

}  // namespace

std::vector<compress::ParameterVector> part_parameters(const idl::SuperquadricReport& report) {
  const auto table = table_of(report);
  std::vector<compress::ParameterVector> out;
  out.reserve(report.parts.size());
  for (const auto& part : report.parts) out.push_back(compress::dequantize(table, part.codes));
  return out;
}

Reconstruction reconstruct(const idl::SuperquadricReport& report, int mesh_resolution) {
  Reconstruction scene;
  const auto table = table_of(report);
  const auto parameters = part_parameters(report);
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    const auto& v = parameters[p];
    // Sizes must be positive for a surface to exist; shapes outside [0.1, 1.9] overflow.
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(v[i] > 0.0)) {
        throw idl::MalformedSample(where(report) + ": parts[" + std::to_string(p) + "]." +
                                   compress::kParameterNames[i] + " = " + std::to_string(v[i]) +
                                   ". Violated constraint: size > 0");
      }
    }
    for (std::size_t i = 3; i < 5; ++i) {
      if (v[i] < superquadric::kMinEpsilon - 1e-3 || v[i] > superquadric::kMaxEpsilon + 1e-3) {
        throw idl::MalformedSample(where(report) + ": parts[" + std::to_string(p) + "]." +
                                   compress::kParameterNames[i] + " = " + std::to_string(v[i]) +
                                   ". Violated constraint: 0.1 <= epsilon <= 1.9");
      }
    }
    PartGeometry part;
    part.label = report.parts[p].label;
    part.primitive = report.parts[p].primitive;
    part.parameters = v;
    for (std::size_t i = 0; i < compress::kParameterCount; ++i) part.error_bound[i] = table.error_bound(i);
    part.mesh = superquadric::surface_mesh(superquadric::Parameters::from_array(v), mesh_resolution);
    scene.parts.push_back(std::move(part));
  }
  if (!report.unexplained_points_draco.empty()) {
    try {
      scene.unexplained_points = compress::decode_points(report.unexplained_points_draco);
    } catch (const compress::DracoError& e) {
      throw idl::MalformedSample(where(report) + ": unexplained_points_draco does not decode: " + e.what());
    }
    if (scene.unexplained_points.size() != report.unexplained_point_count) {
      throw idl::MalformedSample(where(report) + ": unexplained_point_count = " +
                                 std::to_string(report.unexplained_point_count) + " but the Draco blob holds " +
                                 std::to_string(scene.unexplained_points.size()) +
                                 " points. Violated constraint: the counts agree");
    }
  }
  return scene;
}

}  // namespace sfc::listen
