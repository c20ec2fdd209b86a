// A report turned back into geometry: each part's superquadric (dequantized parameters and a
// surface mesh from sfc::superquadric) and the Draco-decoded points no part explains.
//
//   sfc::listen::Reconstruction scene = sfc::listen::reconstruct(report);
//   sfc::listen::write_ply(scene, "out/ranger3d-01-42.ply");
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sfc/compress/draco_codec.hpp"
#include "sfc/compress/parameter_quantization.hpp"
#include "sfc/idl/types.hpp"
#include "sfc/superquadric/mesh.hpp"
#include "sfc/superquadric/model.hpp"

namespace sfc::listen {

struct PartGeometry {
  std::uint32_t label = 0;
  idl::PartPrimitive primitive = idl::PartPrimitive::superquadric;   // a planar patch is a thin box
  compress::ParameterVector parameters{};
  compress::ParameterVector error_bound{};   // per parameter, from the report's quantization
  superquadric::SurfaceMesh mesh;
};

struct Reconstruction {
  std::vector<PartGeometry> parts;
  std::vector<compress::Point> unexplained_points;
};

// The 15 parameters of each part, dequantized with the report's table.
std::vector<compress::ParameterVector> part_parameters(const idl::SuperquadricReport& report);

// Throws idl::MalformedSample when the Draco points do not decode or their count disagrees with
// unexplained_point_count, or a part's parameters are outside the model's valid range.
Reconstruction reconstruct(const idl::SuperquadricReport& report, int mesh_resolution = 24);

}  // namespace sfc::listen
