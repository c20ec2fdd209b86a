# sfc_dds: a small C++ layer over the Cyclone DDS C API for the report topics: participant (with a
# Cyclone XML config file), typed topics, writers per set of partitions, readers, waitsets over
# several readers, reliable + transient-local QoS, and DdsError carrying the failing call and
# dds_strretcode's text. The superquadric report topic has a Cyclone sertype of our own
# (report_sertype.cpp, report_codec.cpp: the idlc type's XCDR bytes straight from/to the C++ value).
find_package(CycloneDDS REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)   # to check an identity's key against its certificate

add_library(sfc_dds
  src/dds_error.cpp
  src/participant.cpp
  src/qos.cpp
  src/endpoint.cpp
  src/waitset.cpp
  src/security.cpp
  src/report_codec.cpp
  src/report_sertype.cpp)
add_library(sfc::dds ALIAS sfc_dds)
target_link_libraries(sfc_dds PUBLIC sfc::idl CycloneDDS::ddsc PRIVATE OpenSSL::Crypto)
target_include_directories(sfc_dds PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sfc_dds PUBLIC cxx_std_20)

# DDS Security plugins. Cyclone loads them by name at run time; Debian 12 puts them outside the
# loader's path (/usr/lib/<multiarch>/libddsc0debian), so find them next to libddsc now and compile
# that directory in as the default (SecurityOptions::library_dir or SFC_DDS_SECURITY_LIBRARY_DIR
# override it at run time). Not found: the default is empty and Cyclone asks the dynamic loader.
get_target_property(_sfc_ddsc_location CycloneDDS::ddsc LOCATION)
get_filename_component(_sfc_ddsc_dir "${_sfc_ddsc_location}" DIRECTORY)
find_library(SFC_DDS_SECURITY_AUTH_LIBRARY NAMES dds_security_auth
  HINTS ${_sfc_ddsc_dir} ${_sfc_ddsc_dir}/libddsc0debian
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian
  DOC "Cyclone DDS Security authentication plugin (its directory is sfc_dds's default library_dir)")
if(SFC_DDS_SECURITY_AUTH_LIBRARY)
  get_filename_component(SFC_DDS_SECURITY_LIBRARY_DIR "${SFC_DDS_SECURITY_AUTH_LIBRARY}" DIRECTORY)
  message(STATUS "Cyclone DDS Security plugins: ${SFC_DDS_SECURITY_LIBRARY_DIR}")
else()
  set(SFC_DDS_SECURITY_LIBRARY_DIR "")
  message(STATUS "Cyclone DDS Security plugins: not found (DDS Security needs library_dir at run time)")
endif()
set_source_files_properties(src/security.cpp PROPERTIES
  COMPILE_DEFINITIONS "SFC_DDS_SECURITY_LIBRARY_DIR=\"${SFC_DDS_SECURITY_LIBRARY_DIR}\"")

install(TARGETS sfc_dds ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dds)
install(DIRECTORY include/sfc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
