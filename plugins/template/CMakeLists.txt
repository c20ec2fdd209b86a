# The template plugin. Builds inside the SFC Brick tree and, unchanged, out of tree against an
# installed SDK:  cmake -S . -B build -DCMAKE_PREFIX_PATH=<sdk prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET sfc::sdk)
  project(sfc_template_plugin LANGUAGES CXX)
  find_package(SfcBrick 0.1 REQUIRED)
endif()

sfc_add_plugin(scale SOURCES template_plugin.cpp)
