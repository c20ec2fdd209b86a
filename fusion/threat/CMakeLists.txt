# sfc_threat: the threat check — an inspection's underside registered onto the vehicle's
# reference and compared as the scanner sees it.
add_library(sfc_threat
  src/check.cpp
  src/reference_store.cpp
  src/underside.cpp
)
add_library(sfc::threat ALIAS sfc_threat)
target_include_directories(sfc_threat PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(nlohmann_json REQUIRED)
target_link_libraries(sfc_threat PUBLIC sfc::geometry PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(sfc_threat PUBLIC cxx_std_20)

install(TARGETS sfc_threat
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ranger3d)
install(DIRECTORY include/sfc/threat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sfc COMPONENT dev)
