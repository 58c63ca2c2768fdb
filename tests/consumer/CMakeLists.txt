# A downstream project: find_package(raycert) and call both libraries.
cmake_minimum_required(VERSION 3.25)
project(raycert_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(raycert REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE raycert::raycert raycert::exact)
