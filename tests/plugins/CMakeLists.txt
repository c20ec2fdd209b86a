# The SDK as plugin authors meet it: installed, found with find_package, building the template.
add_test(NAME sdk.out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(sdk.out_of_tree_plugin PROPERTIES LABELS "sdk" TIMEOUT 300)
