# The raycert command: build/<preset>/raycert.
find_package(CLI11 REQUIRED)

add_executable(raycert_cli main.cpp demo.cpp fuzz_cmd.cpp validate_cmd.cpp render_cmd.cpp costs_cmd.cpp)
set_target_properties(raycert_cli PROPERTIES
  OUTPUT_NAME raycert
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(raycert_cli PRIVATE raycert::exact raycert_sets raycert_fuzz raycert_validate CLI11::CLI11)
install(TARGETS raycert_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Embree 3 as a peer in `raycert costs` (cli/embree_peer.h), when Debian's libembree-dev is there
find_package(embree 3 QUIET)
if(embree_FOUND)
  target_sources(raycert_cli PRIVATE embree_peer.cpp)
  target_link_libraries(raycert_cli PRIVATE embree)
  target_include_directories(raycert_cli PRIVATE ${PROJECT_SOURCE_DIR}/peers)
  target_compile_definitions(raycert_cli PRIVATE RAYCERT_WITH_EMBREE)
endif()
