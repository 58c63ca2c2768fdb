# The public model set (scripts/models.list): the script installs Debian's libcgal-demo when
# it is missing, extracts the models and runs the test; ctest reports it skipped (77) where
# the package cannot be installed.
add_executable(test_model_set model_set_test.cpp)
target_link_libraries(test_model_set PRIVATE raycert::exact raycert_sets CGAL::CGAL GTest::gtest_main)
add_test(NAME model_set COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/model_set.sh $<TARGET_FILE:test_model_set>
                                ${PROJECT_BINARY_DIR}/models)
set_tests_properties(model_set PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
