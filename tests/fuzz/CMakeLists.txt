raycert_test(test_fuzz_sets SOURCES polyhedral_sets_test.cpp LIBS raycert::exact raycert_sets)
raycert_test(test_fuzz_campaign SOURCES campaign_test.cpp LIBS raycert_fuzz)
target_compile_definitions(test_fuzz_campaign PRIVATE RAYCERT_NAIVE_PLUGIN="$<TARGET_FILE:raycert_naive_plugin>")
add_dependencies(test_fuzz_campaign raycert_naive_plugin)

# raycert fuzz end to end: a short campaign, a shard-and-merge, a replay of its reproducers
add_test(NAME fuzz_command COMMAND ${CMAKE_COMMAND} -DRAYCERT=$<TARGET_FILE:raycert_cli> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_command
         -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_command.cmake)
# merge takes exactly the shards of one campaign, every number range-checked; zero work is
# an error; invalid reproducer rays never reach a tier
add_test(NAME fuzz_merge_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/merge_checks.sh $<TARGET_FILE:raycert_cli>
         ${CMAKE_CURRENT_BINARY_DIR}/merge_checks)
# the documented shard recipe on GNU parallel: 4 shards merged equal the unsharded run
add_test(NAME fuzz_parallel_shards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_shards.sh $<TARGET_FILE:raycert_cli>
         ${CMAKE_CURRENT_BINARY_DIR}/parallel_shards)
# Every reproducer file dropped into tests/regress/ is a regression test: certified equals
# exact and robust keeps its bound, recomputed when the test runs.
file(GLOB regress_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/regress/*.jsonl)
foreach(f IN LISTS regress_files)
  get_filename_component(n ${f} NAME_WE)
  add_test(NAME regress_${n} COMMAND raycert_cli replay --regress ${f})
endforeach()

# Pictures (render, plots with and without gnuplot) and the cost table.
add_test(NAME pictures_and_costs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pictures.sh $<TARGET_FILE:raycert_cli>
                                         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pictures)
set_tests_properties(pictures_and_costs PROPERTIES TIMEOUT 600)
