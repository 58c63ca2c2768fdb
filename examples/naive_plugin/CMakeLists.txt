# A deliberately naive plug-in for `raycert fuzz --plugin` (and the test that the fuzzer
# catches it). A user's own plug-in needs only src/raycert/plugin.h.
add_library(raycert_naive_plugin MODULE naive_plugin.c)
target_include_directories(raycert_naive_plugin PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(raycert_naive_plugin PROPERTIES PREFIX "" OUTPUT_NAME naive_plugin
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
target_link_libraries(raycert_naive_plugin PRIVATE m)
