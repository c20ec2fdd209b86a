# sfc-scene: randomized vehicle scenes for benchmarks and a look at a scene (`sfc scene ...` runs it).
find_package(CLI11 REQUIRED)

add_executable(sfc-scene main.cpp)
# sfc::core only for where the shipped scenes are (<prefix>/share/sfc/configs/scenes).
target_link_libraries(sfc-scene PRIVATE sfc::sim sfc::range sfc::core CLI11::CLI11)
install(TARGETS sfc-scene RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ranger3d)

if(BUILD_TESTING)
  # The tool end to end: a written scene loads back, and bad input is named with what is valid.
  set(_scenes ${PROJECT_SOURCE_DIR}/configs/scenes)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/sedan-3.yaml)
  add_test(NAME scene.cli_random_writes_a_scene
           COMMAND sfc-scene random --vehicle sedan --seed 3 --object box:s --remove muffler --scenes ${_scenes} -o ${_out})
  set_tests_properties(scene.cli_random_writes_a_scene PROPERTIES LABELS sim FIXTURES_SETUP scene_cli_file
                       PASS_REGULAR_EXPRESSION "sedan-3\\.yaml: 27 parts, 5 passes, object box \\(s, 0\\.25 L\\) at ")
  add_test(NAME scene.cli_show_loads_the_written_scene COMMAND sfc-scene show ${_out})
  set_tests_properties(scene.cli_show_loads_the_written_scene PROPERTIES LABELS sim FIXTURES_REQUIRED scene_cli_file
                       PASS_REGULAR_EXPRESSION "generated from sedan, seed 3: parked .*removed: muffler.*foreign object: id 28, box, size class s \\(0\\.25 L\\)")
  add_test(NAME scene.cli_show_marks_parts_out_of_reach COMMAND sfc-scene show small_truck --scenes ${_scenes})
  set_tests_properties(scene.cli_show_marks_parts_out_of_reach PROPERTIES LABELS sim
                       PASS_REGULAR_EXPRESSION "bed_floor +sheet +plane +4\\.000 +0\\.000 +0\\.800 .* out of the scanner's reach")
  add_test(NAME scene.cli_lists_through_the_toolbox COMMAND sfc scene list --scenes ${_scenes})
  set_tests_properties(scene.cli_lists_through_the_toolbox PROPERTIES LABELS sim
                       PASS_REGULAR_EXPRESSION "vehicles \\([^)]*\\): .*pickup, sedan, .*small_truck, suv, van")
  add_test(NAME scene.cli_names_a_bad_shape COMMAND sfc-scene random --vehicle sedan --object cube:s --scenes ${_scenes})
  set_tests_properties(scene.cli_names_a_bad_shape PROPERTIES LABELS sim
                       PASS_REGULAR_EXPRESSION "--object cube:s: shape 'cube' is not one of: box, pipe, flat_package, ball, brick, random")
  add_test(NAME scene.cli_names_the_nearest_vehicle COMMAND sfc-scene random --vehicle sedna --scenes ${_scenes})
  set_tests_properties(scene.cli_names_the_nearest_vehicle PROPERTIES LABELS sim
                       PASS_REGULAR_EXPRESSION "--vehicle sedna: no scene .*sedna\\.yaml\\. Did you mean 'sedan'\\? Vehicles in ")
  add_test(NAME scene.cli_names_the_nearest_part COMMAND sfc-scene random --vehicle van --remove mufler --scenes ${_scenes})
  set_tests_properties(scene.cli_names_the_nearest_part PROPERTIES LABELS sim
                       PASS_REGULAR_EXPRESSION "remove = 'mufler': scene 'van' has no part of that name\\. Did you mean 'muffler'\\?")
endif()
