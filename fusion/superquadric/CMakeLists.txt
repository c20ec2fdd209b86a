# sfc_superquadric: superquadric model, fitting and meshing (issue 3). Usable without the host.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

add_library(sfc_superquadric
  src/model.cpp
  src/mesh.cpp
  src/mesh_io.cpp
  src/cost.cpp
  src/problem.cpp
  src/levenberg_marquardt.cpp
  src/nlopt_solver.cpp
  src/initialize.cpp
  src/fit.cpp
  src/density_filter.cpp
  src/normal_convergence.cpp
  src/multi_part.cpp
  src/canonicalize.cpp
  src/statistics.cpp
  src/distance.cpp
)
add_library(sfc::superquadric ALIAS sfc_superquadric)
target_include_directories(sfc_superquadric PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sfc_superquadric PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt Threads::Threads)
target_compile_features(sfc_superquadric PUBLIC cxx_std_20)

install(TARGETS sfc_superquadric
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ranger3d)
install(DIRECTORY include/sfc/superquadric DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sfc COMPONENT dev)
