#!/bin/bash -eu
# Builds raycert's libFuzzer targets (fuzz/targets/) for ClusterFuzzLite and OSS-Fuzz and
# puts them in $OUT with their seed corpora (fuzz_<target>_seed_corpus.zip) and the scene
# target's dictionary (fuzz_scene.dict).
# The environment gives the compiler ($CXX; the project has no C sources, so $CC and
# $CFLAGS go unused), the sanitizer and coverage flags ($CXXFLAGS, which CMake reads on
# the first configure) and the engine's link flags ($LIB_FUZZING_ENGINE).
# GMP, MPFR and MPFI are linked statically: the image that runs the fuzzers does not have
# them. find_library is told to look for .a files only after project() (the platform
# files set the suffixes there, so a -D on the command line would not hold); static
# libraries are order-sensitive and the CMake link line puts MPFI last, so MPFR and GMP
# are named once more at the very end.

build="$WORK/raycert-build"
static="$WORK/raycert-static-libraries.cmake"
echo 'set(CMAKE_FIND_LIBRARY_SUFFIXES .a)' > "$static"
cmake -S "$SRC/raycert" -B "$build" -G Ninja \
  -DCMAKE_CXX_COMPILER="$CXX" \
  "-DCMAKE_PROJECT_INCLUDE=$static" \
  "-DCMAKE_CXX_STANDARD_LIBRARIES=-l:libmpfr.a -l:libgmp.a" \
  -DRAYCERT_BUILD_CLI=OFF -DRAYCERT_BUILD_TESTS=OFF -DRAYCERT_BUILD_BENCH=OFF \
  -DRAYCERT_BUILD_FUZZ_REPLAY=OFF \
  "-DRAYCERT_FUZZING_ENGINE=$LIB_FUZZING_ENGINE"

targets=(planar polygon polyhedral mesh quadric transformed scene)
cmake --build "$build" --target "${targets[@]/#/fuzz_}"

for t in "${targets[@]}"; do
  cp "$build/fuzz/targets/fuzz_$t" "$OUT/"
  rm -f "$OUT/fuzz_${t}_seed_corpus.zip"
  zip -q -j "$OUT/fuzz_${t}_seed_corpus.zip" "$SRC/raycert/fuzz/corpus/$t"/*
done
cp "$SRC/raycert/fuzz/targets/scene.dict" "$OUT/fuzz_scene.dict"
