raycert_test(test_core SOURCES ulp_test.cpp dd_test.cpp rounding_test.cpp expansion_test.cpp interval_test.cpp
             ball_test.cpp
             LIBS raycert::exact)
