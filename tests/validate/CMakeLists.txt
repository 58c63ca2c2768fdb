raycert_test(test_validate SOURCES validate_test.cpp LIBS raycert_validate)

# raycert validate from the shell (injected errors, malformed and missing rows, Embree
# records, replay, bad usage).
if(TARGET raycert_cli)
  add_test(NAME validate_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli.sh $<TARGET_FILE:raycert_cli>
                                     ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set_tests_properties(validate_cli PROPERTIES TIMEOUT 300)
endif()
