# sfc_vehicle: one model per inspection — the passes' range images registered and fused into one
# surface, moved into the vehicle's own frame, segmented once and fitted part by part.
add_library(sfc_vehicle
  src/inspection_model.cpp
  src/mesh_measures.cpp
  src/vehicle_frame.cpp
  src/vehicle_model.cpp
)
add_library(sfc::vehicle ALIAS sfc_vehicle)
target_include_directories(sfc_vehicle PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sfc_vehicle PUBLIC sfc::geometry sfc::superquadric)
target_compile_features(sfc_vehicle PUBLIC cxx_std_20)

install(TARGETS sfc_vehicle
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ranger3d)
install(DIRECTORY include/sfc/vehicle DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sfc COMPONENT dev)
