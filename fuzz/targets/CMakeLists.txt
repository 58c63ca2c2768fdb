# Coverage-guided fuzz targets (docs/fuzzing.md): one source per target, each defining
# LLVMFuzzerTestOneInput. Three ways to build them:
#   - always (any compiler): fuzz_<target>_replay, the target with replay_main.cpp, and a
#     ctest test that replays the seed corpus fuzz/corpus/<target>/;
#   - RAYCERT_LIBFUZZER=ON with clang, when -fsanitize=fuzzer links: fuzz_<target>, a
#     libFuzzer binary with -fsanitize=fuzzer,address,undefined, and the libraries
#     instrumented for coverage and the same sanitizers;
#   - RAYCERT_FUZZING_ENGINE set (ClusterFuzzLite, OSS-Fuzz: $LIB_FUZZING_ENGINE):
#     fuzz_<target> linked with those flags; compile flags come from CFLAGS/CXXFLAGS.
option(RAYCERT_LIBFUZZER "Build the libFuzzer targets (clang: -fsanitize=fuzzer,address,undefined)" OFF)
option(RAYCERT_BUILD_FUZZ_REPLAY "Build the fuzz targets' replay programs and their ctest tests" ${RAYCERT_TOP_LEVEL})
set(RAYCERT_FUZZING_ENGINE "" CACHE STRING
    "Link flags of an external fuzzing engine (e.g. -fsanitize=fuzzer); instead of RAYCERT_LIBFUZZER")

set(raycert_fuzz_targets planar polygon polyhedral mesh quadric torus algebraic revolution transformed scene implicit_expr)
set(raycert_corpus_dir ${PROJECT_SOURCE_DIR}/fuzz/corpus)

# raycert_fuzz_executable(name source LINK_OPTIONS ...): a fuzz program over the exact tier.
function(raycert_fuzz_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;COMPILE_OPTIONS;LINK_OPTIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE raycert::exact)
  target_compile_options(${name} PRIVATE ${ARG_COMPILE_OPTIONS})
  target_link_options(${name} PRIVATE ${ARG_LINK_OPTIONS})
endfunction()

if(RAYCERT_BUILD_FUZZ_REPLAY)
  foreach(t IN LISTS raycert_fuzz_targets)
    raycert_fuzz_executable(fuzz_${t}_replay SOURCES ${t}.cpp replay_main.cpp)
    add_test(NAME fuzz.replay_${t} COMMAND fuzz_${t}_replay ${raycert_corpus_dir}/${t})
    set_tests_properties(fuzz.replay_${t} PROPERTIES TIMEOUT 60)
  endforeach()
endif()

if(RAYCERT_FUZZING_ENGINE)
  separate_arguments(engine UNIX_COMMAND "${RAYCERT_FUZZING_ENGINE}")
  foreach(t IN LISTS raycert_fuzz_targets)
    raycert_fuzz_executable(fuzz_${t} SOURCES ${t}.cpp LINK_OPTIONS ${engine})
  endforeach()
elseif(RAYCERT_LIBFUZZER)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
    set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
    check_cxx_source_compiles([[
      #include <cstddef>
      #include <cstdint>
      extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
    ]] RAYCERT_FUZZER_LINKS)
    unset(CMAKE_REQUIRED_FLAGS)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "RAYCERT_LIBFUZZER needs clang (the C++ compiler is ${CMAKE_CXX_COMPILER_ID}): no libFuzzer targets")
  elseif(NOT RAYCERT_FUZZER_LINKS)
    message(WARNING "RAYCERT_LIBFUZZER: -fsanitize=fuzzer does not link (Debian: install libclang-rt-14-dev): "
                    "no libFuzzer targets")
  else()
    # A finding must stop the run: UBSan aborts instead of printing and going on.
    set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)
    # The libraries carry the coverage instrumentation (libFuzzer learns from their
    # branches) and the sanitizers; whatever links them also links the sanitizer runtimes.
    foreach(lib raycert raycert_exact)
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
      target_link_options(${lib} INTERFACE "$<BUILD_INTERFACE:${sanitizers}>")
    endforeach()
    foreach(t IN LISTS raycert_fuzz_targets)
      raycert_fuzz_executable(fuzz_${t} SOURCES ${t}.cpp COMPILE_OPTIONS -fsanitize=fuzzer ${sanitizers}
                              LINK_OPTIONS -fsanitize=fuzzer ${sanitizers})
    endforeach()
    message(STATUS "libFuzzer targets: ${raycert_fuzz_targets}")
  endif()
endif()
