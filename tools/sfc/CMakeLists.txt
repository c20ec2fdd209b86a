add_executable(sfc sfc.cpp)
target_compile_definitions(sfc PRIVATE SFC_VERSION="${PROJECT_VERSION}")
install(TARGETS sfc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
