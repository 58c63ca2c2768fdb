raycert_test(test_fuzz_sets SOURCES polyhedral_sets_test.cpp LIBS raycert::exact raycert_sets)
