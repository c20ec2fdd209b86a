# sfc_geometry: point/mesh types and IO, organized-grid meshing, normals, ICP, integration,
# cleaning, curvature and Fast Marching Watersheds segmentation.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)

add_library(sfc_geometry
  src/curvature.cpp
  src/icp.cpp
  src/mesh_cleaning.cpp
  src/mesh_io.cpp
  src/normals.cpp
  src/organized_grid.cpp
  src/organized_io.cpp
  src/organized_meshing.cpp
  src/part_segmentation.cpp
  src/surface_pieces.cpp
  src/segmentation_scores.cpp
  src/vertex_adjacency.cpp
  src/volumetric_integration.cpp
  src/watershed_segmentation.cpp
  src/pcd_reader.cpp
  src/ply_reader.cpp
  src/point_io.cpp
  src/point_normals.cpp
  src/point_sampling.cpp
  src/text_points_reader.cpp
  src/writers.cpp
)
add_library(sfc::geometry ALIAS sfc_geometry)
target_include_directories(sfc_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sfc_geometry PUBLIC Eigen3::Eigen nanoflann::nanoflann)
target_compile_features(sfc_geometry PUBLIC cxx_std_20)

install(TARGETS sfc_geometry
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ranger3d
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY include/sfc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
