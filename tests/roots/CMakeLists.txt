raycert_test(test_roots SOURCES quadratic_test.cpp LIBS raycert::exact)
