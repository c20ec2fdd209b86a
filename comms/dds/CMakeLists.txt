# sfc_dds: a small C++ layer over the Cyclone DDS C API for the report topics: participant (with a
# Cyclone XML config file), typed topics, writers per set of partitions, readers, reliable +
# transient-local QoS, and DdsError carrying the failing call and dds_strretcode's text.
find_package(CycloneDDS REQUIRED)

add_library(sfc_dds
  src/dds_error.cpp
  src/participant.cpp
  src/qos.cpp
  src/endpoint.cpp)
add_library(sfc::dds ALIAS sfc_dds)
target_link_libraries(sfc_dds PUBLIC sfc::idl CycloneDDS::ddsc)
target_include_directories(sfc_dds PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sfc_dds PUBLIC cxx_std_20)

install(TARGETS sfc_dds ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/sfc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
