find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

add_library(sfc_sim
  src/part_geometry.cpp
  src/ray_caster.cpp
  src/scanner_geometry.cpp
  src/scene.cpp
  src/scene_generator.cpp
  src/simulator.cpp
  src/trajectory_poses.cpp)
add_library(sfc::sim ALIAS sfc_sim)
target_include_directories(sfc_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sfc_sim PUBLIC sfc::range sfc::superquadric Eigen3::Eigen PRIVATE yaml-cpp)
target_compile_features(sfc_sim PUBLIC cxx_std_20)

install(TARGETS sfc_sim ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ranger3d)
install(DIRECTORY include/sfc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)

add_subdirectory(plugin)
