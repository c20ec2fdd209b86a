# sfc-reference: a brick's vehicle references by hand (list, show, record, merge, diff).
find_package(CLI11 REQUIRED)
add_executable(sfc-reference sfc_reference.cpp)
target_link_libraries(sfc-reference PRIVATE sfc::threat CLI11::CLI11)
install(TARGETS sfc-reference RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ranger3d)
