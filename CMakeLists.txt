cmake_minimum_required(VERSION 3.25)
project(raycert VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Ray–primitive intersection with certified answers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(RAYCERT_TOP_LEVEL ON)
else()
  set(RAYCERT_TOP_LEVEL OFF)
endif()
option(RAYCERT_BUILD_CLI "Build the raycert command" ${RAYCERT_TOP_LEVEL})
option(RAYCERT_BUILD_TESTS "Build the tests" ${RAYCERT_TOP_LEVEL})
option(RAYCERT_BUILD_BENCH "Build the benchmarks" ${RAYCERT_TOP_LEVEL})
option(RAYCERT_BUILD_PYTHON "Build the Python module (when pybind11 is found)" ON)
# DESIGN.md: on when the build machine supports it (x86-64-v3: FMA, AVX2, BMI2, …), so that
# std::fma in the error-free transformations is one instruction, not a call into libm: the
# robust and certified tiers run 25–45 % faster (bench_peers, docs/ACCURACY.md). The results
# are the same bit for bit (std::fma is correctly rounded either way, and -ffp-contract=off
# keeps the compiler from fusing on its own); the binaries need such a CPU.
set(raycert_fma_default OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
                        RAYCERT_CPU_HAS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(RAYCERT_CPU_HAS_X86_64_V3)
    set(raycert_fma_default ON)
  endif()
endif()
option(RAYCERT_NATIVE_FMA "Build with -march=x86-64-v3 so std::fma is one instruction" ${raycert_fma_default})

# Floating-point hygiene: the compiler never fuses on its own; FMA only through std::fma.
add_compile_options(-ffp-contract=off -Wall -Wextra)
if(RAYCERT_NATIVE_FMA)
  add_compile_options(-march=x86-64-v3)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(RC_GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(RC_MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(CGAL 5.5 REQUIRED)
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

include(GNUInstallDirs)
include(cmake/raycert_helpers.cmake)

# --- raycert::raycert: the floating-point library (no CGAL) ---------------------------
add_library(raycert STATIC
  src/raycert/shapes/planar.cpp
  src/raycert/intersect/planar.cpp
  src/raycert/intersect/polyhedral.cpp
  src/raycert/shapes/polyhedral.cpp
  src/raycert/shapes/mesh.cpp
  src/raycert/shapes/mesh_io.cpp
  src/raycert/accel/bvh.cpp
  src/raycert/intersect/mesh.cpp
  src/raycert/shapes/polygon.cpp
  src/raycert/intersect/polygon.cpp
  src/raycert/scene/shape.cpp
  src/raycert/scene/transform.cpp
  src/raycert/shapes/quadric.cpp
  src/raycert/shapes/capped.cpp
  src/raycert/shapes/cylinder.cpp
  src/raycert/shapes/cone.cpp
  src/raycert/roots/quadratic.cpp
  src/raycert/roots/cubic.cpp
  src/raycert/roots/quartic.cpp
  src/raycert/roots/polynomial.cpp
  src/raycert/intersect/quadric.cpp
  src/raycert/intersect/capped.cpp
  src/raycert/shapes/polynomial_surface.cpp
  src/raycert/intersect/polynomial_surface.cpp
  src/raycert/shapes/expr.cpp
  src/raycert/core/ball.cpp
  src/raycert/csg/csg.cpp
  src/raycert/shapes/implicit.cpp
  src/raycert/intersect/implicit.cpp
  src/raycert/scene/scene_io.cpp
  src/raycert/scene/output_file.cpp
  src/raycert/scene/trace.cpp
  src/raycert/scene/bounds.cpp
  src/raycert/scene/scene_index.cpp)
add_library(raycert::raycert ALIAS raycert)
target_include_directories(raycert PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# JSON is an implementation detail of the scene reader: no nlohmann type in a public header.
target_link_libraries(raycert PRIVATE nlohmann_json::nlohmann_json)

# --- raycert::exact: CGAL counterparts, the certified tier, correct rounding -----------
add_library(raycert_exact STATIC
  exact/raycert/exact/rounding.cpp
  exact/raycert/exact/planar_exact.cpp
  exact/raycert/exact/polyhedral_exact.cpp
  exact/raycert/exact/transform_exact.cpp
  exact/raycert/exact/qfield.cpp
  exact/raycert/exact/quadric_exact.cpp
  exact/raycert/exact/capped_exact.cpp
  exact/raycert/exact/polygon_exact.cpp
  exact/raycert/exact/mesh_exact.cpp
  exact/raycert/exact/algebraic.cpp
  exact/raycert/exact/algebraic_roots.cpp
  exact/raycert/exact/polynomial_surface_exact.cpp
  exact/raycert/exact/implicit_exact.cpp
  exact/raycert/exact/trace.cpp
  exact/raycert/exact/scene.cpp
  exact/raycert/exact/peers.cpp)
add_library(raycert::exact ALIAS raycert_exact)
set_target_properties(raycert_exact PROPERTIES EXPORT_NAME exact)
target_include_directories(raycert_exact PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/exact>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(raycert_exact PUBLIC raycert PkgConfig::RC_GMP PkgConfig::RC_MPFR
                      PRIVATE $<BUILD_INTERFACE:CGAL::CGAL> ${MPFI_LIBRARY})
target_include_directories(raycert_exact PRIVATE ${MPFI_INCLUDE_DIR})
target_compile_definitions(raycert_exact PRIVATE CGAL_USE_MPFI)
# CGAL's interval filters need the rounding mode respected; keep the flag in exact/.
set_source_files_properties(exact/raycert/exact/planar_exact.cpp exact/raycert/exact/polyhedral_exact.cpp
                            exact/raycert/exact/algebraic_roots.cpp exact/raycert/exact/peers.cpp
                            PROPERTIES COMPILE_OPTIONS -frounding-math)

# --- raycert_sets: the seeded ray sets and the family catalogue, one generator interface
# (sets/raycert/sets/families.h), shared by tests, benchmarks and the fuzzer ----------------
add_library(raycert_sets STATIC sets/raycert/sets/planar_sets.cpp sets/raycert/sets/mesh_sets.cpp
            sets/raycert/sets/polyhedral_sets.cpp sets/raycert/sets/quadric_sets.cpp sets/raycert/sets/polynomial_sets.cpp
            sets/raycert/sets/implicit_sets.cpp sets/raycert/sets/csg_sets.cpp
            sets/raycert/sets/families.cpp)
target_include_directories(raycert_sets PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/sets>)
target_link_libraries(raycert_sets PUBLIC raycert)
# The public model set (CGAL's data set in Debian's libcgal-demo, a local file of the
# archive, not a download): the models the tests and the fuzz family `model` use, extracted
# into the build folder at configure time when the package is installed
# (scripts/model_set.sh installs it and extracts them too).
set(RAYCERT_CGAL_DATA /usr/share/doc/libcgal-dev/data.tar.gz)
set(RAYCERT_MODEL_DIR ${PROJECT_BINARY_DIR}/models)
file(STRINGS ${PROJECT_SOURCE_DIR}/scripts/models.list raycert_models REGEX "^[^#]")
if(EXISTS ${RAYCERT_CGAL_DATA})
  set(raycert_model_patterns)
  foreach(m IN LISTS raycert_models)
    list(APPEND raycert_model_patterns data/meshes/${m})
  endforeach()
  file(ARCHIVE_EXTRACT INPUT ${RAYCERT_CGAL_DATA} DESTINATION ${PROJECT_BINARY_DIR}/models-tar
       PATTERNS ${raycert_model_patterns})
  file(MAKE_DIRECTORY ${RAYCERT_MODEL_DIR})
  foreach(m IN LISTS raycert_models)
    file(COPY_FILE ${PROJECT_BINARY_DIR}/models-tar/data/meshes/${m} ${RAYCERT_MODEL_DIR}/${m} ONLY_IF_DIFFERENT)
  endforeach()
else()
  message(STATUS "raycert: no ${RAYCERT_CGAL_DATA} (Debian's libcgal-demo): the model tests and the fuzz family 'model' will be skipped")
endif()
set_source_files_properties(sets/raycert/sets/mesh_sets.cpp sets/raycert/sets/families.cpp PROPERTIES
                            COMPILE_DEFINITIONS "RAYCERT_MODEL_DIR=\"${RAYCERT_MODEL_DIR}\"")
# --- raycert_fuzz: the precision fuzzer (campaigns, reports, reproducers) ---------------
find_package(Threads REQUIRED)
# the commit results.json names, stamped at every build (cmake/commit.cmake)
set(raycert_commit_cpp ${PROJECT_BINARY_DIR}/generated/raycert_commit.cpp)
add_custom_target(raycert_commit ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${raycert_commit_cpp} -P ${PROJECT_SOURCE_DIR}/cmake/commit.cmake
  BYPRODUCTS ${raycert_commit_cpp} VERBATIM)
set_source_files_properties(${raycert_commit_cpp} PROPERTIES GENERATED TRUE)
add_library(raycert_fuzz STATIC fuzz/raycert/fuzz/campaign.cpp
            fuzz/raycert/fuzz/report.cpp fuzz/raycert/fuzz/plugin_loader.cpp fuzz/raycert/fuzz/plot.cpp
            ${raycert_commit_cpp})
add_dependencies(raycert_fuzz raycert_commit)
find_package(PNG REQUIRED)
target_include_directories(raycert_fuzz PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/fuzz>)
target_link_libraries(raycert_fuzz PUBLIC raycert_sets raycert::exact Threads::Threads ${CMAKE_DL_LIBS}
                      PRIVATE nlohmann_json::nlohmann_json PNG::PNG)
# what results.json says about the build (the commit: raycert_commit above)
string(TOUPPER "${CMAKE_BUILD_TYPE}" raycert_bt)
set_source_files_properties(fuzz/raycert/fuzz/report.cpp PROPERTIES COMPILE_DEFINITIONS
  "RAYCERT_VERSION=\"${PROJECT_VERSION}\";RAYCERT_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";RAYCERT_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${raycert_bt}} -ffp-contract=off\"")

# --- raycert_validate: judging another tracer's hits against exact (validate/) ------------
add_library(raycert_validate STATIC validate/raycert/validate/validate.cpp validate/raycert/validate/hits_input.cpp
            validate/raycert/validate/repro.cpp)
target_include_directories(raycert_validate PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/validate>)
target_link_libraries(raycert_validate PUBLIC raycert::exact PRIVATE nlohmann_json::nlohmann_json)

# --- the command, tests, benchmarks ------------------------------------------------------
if(RAYCERT_BUILD_CLI)
  add_subdirectory(cli)
  enable_language(C)
  add_subdirectory(examples/naive_plugin)
endif()
if(RAYCERT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RAYCERT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RAYCERT_BUILD_CLI)
  add_subdirectory(examples/embree_check)  # after the tests: it registers one
endif()
if(RAYCERT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(fuzz/targets)

# --- install and package config ------------------------------------------------------------
install(TARGETS raycert raycert_exact EXPORT raycertTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public headers: src/ (the shapes, the fast and robust tiers, scenes) and exact/'s
# double-speaking ones (certified.h, intersect.h, trace.h, scene.h). Internal headers are
# not installed: *_impl.h and *_detail.h, and exact/'s GMP-speaking exact.h, qfield.h,
# quadric_exact.h, rounding.h.
install(DIRECTORY src/raycert DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h" PATTERN "*_impl.h" EXCLUDE PATTERN "*_detail.h" EXCLUDE)
install(FILES exact/raycert/exact/certified.h exact/raycert/exact/intersect.h exact/raycert/exact/trace.h
              exact/raycert/exact/scene.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/raycert/exact)
install(EXPORT raycertTargets NAMESPACE raycert:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raycert)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/raycertConfig.cmake.in
  ${PROJECT_BINARY_DIR}/raycertConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raycert)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/raycertConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/raycertConfig.cmake ${PROJECT_BINARY_DIR}/raycertConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/raycert)
