cmake_minimum_required(VERSION 3.25)
project(SfcBrick VERSION 0.1.0 DESCRIPTION "Sensor brick runtime for security robots" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

include(GNUInstallDirs)
add_compile_definitions(SFC_VERSION="${PROJECT_VERSION}")
include(CTest)

# Build tree mirrors the installed tree: executables in bin/, plugins in lib/sfc/plugins/,
# so the host finds its plugins relative to itself in both places.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(SFC_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/sfc/plugins)
set(SFC_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/sfc/plugins)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(SFC_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address;undefined' or 'thread'")
if(SFC_SANITIZE)
  list(JOIN SFC_SANITIZE "," _sfc_sanitizers)
  add_compile_options(-fsanitize=${_sfc_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${_sfc_sanitizers})
endif()

# The `fuzz` preset: tests/fuzz's harnesses as libFuzzer binaries (clang), everything they use
# instrumented for coverage.
option(SFC_FUZZ "Build the fuzz harnesses with libFuzzer (needs clang)" OFF)
if(SFC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

option(SFC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(SFC_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/plugins/cmake)

# Parts of an area grow in separate folders; an area lists them all and adds those present.
# SFC_SKIP_PARTS leaves named parts out (their sources and tests), e.g. for a quick host-only build.
set(SFC_SKIP_PARTS "" CACHE STRING "Parts to leave out of the build, e.g. 'geometry;dds'")
function(sfc_add_present_subdirectories)
  foreach(part IN LISTS ARGN)
    if(part IN_LIST SFC_SKIP_PARTS)
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
    endif()
  endforeach()
endfunction()

add_subdirectory(plugins)
add_subdirectory(core)
add_subdirectory(fusion)
add_subdirectory(sensors)
add_subdirectory(comms)
add_subdirectory(tools)
add_subdirectory(configs)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
include(cmake/Packaging.cmake)
