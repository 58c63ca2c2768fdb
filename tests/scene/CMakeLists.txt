raycert_test(test_scene_io SOURCES scene_io_test.cpp LIBS raycert::exact)
