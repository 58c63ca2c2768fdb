# Embree 3 as a peer (Debian's libembree-dev): built when it is found.
find_package(embree 3 QUIET)
if(embree_FOUND)
  add_executable(embree_check embree_check.cpp)
  target_link_libraries(embree_check PRIVATE embree raycert::exact)
  set(RAYCERT_HAVE_EMBREE ON PARENT_SCOPE)
else()
  message(STATUS "raycert: Embree 3 not found (libembree-dev): examples/embree_check is not built")
endif()

# The real peer, judged: validate flags every leak of Embree's default mode (each miss of a
# ray from inside the closed mesh, counted from Embree's own records) and robust mode has no
# false miss or false hit on rays through no edge or vertex.
if(TARGET embree_check AND RAYCERT_BUILD_TESTS)
  add_test(NAME embree_check_validates
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:raycert_cli> $<TARGET_FILE:embree_check>
                   ${CMAKE_CURRENT_BINARY_DIR}/run --rays 500 --check)
  set_tests_properties(embree_check_validates PROPERTIES TIMEOUT 300)
endif()
