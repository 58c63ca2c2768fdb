add_executable(raycert_cli main.cpp)
