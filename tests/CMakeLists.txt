find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
add_subdirectory(intersect)
add_subdirectory(roots)
add_subdirectory(scene)
add_subdirectory(fuzz)
add_subdirectory(validate)
add_subdirectory(models)

# The installed package config works for a downstream project.
add_test(NAME package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)

# The README's main command runs clean: certified never disagrees with exact.
add_test(NAME demo_runs COMMAND raycert_cli demo --rays 2000)
# The README's main command on every family (fewer rays): certified never disagrees.
add_test(NAME fuzz_default_runs COMMAND raycert_cli fuzz --rays 96 --quiet --out-dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_default)
