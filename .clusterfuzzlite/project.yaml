# ClusterFuzzLite / OSS-Fuzz project (docs/fuzzing.md). Ubuntu 24.04 base image: its
# packages meet the build's minimums (CGAL 5.5, nlohmann-json 3.11, CMake 3.25), which
# the default Ubuntu 20.04 image does not.
language: c++
base_os_version: ubuntu-24-04
