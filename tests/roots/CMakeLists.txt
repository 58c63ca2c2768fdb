raycert_test(test_roots SOURCES quadratic_test.cpp LIBS raycert::exact)
# The cubic, quartic and polynomial solvers, checked with exact rationals (GMP, no CGAL).
raycert_test(test_roots_cubic SOURCES cubic_test.cpp LIBS raycert::raycert PkgConfig::RC_GMP)
raycert_test(test_roots_quartic SOURCES quartic_test.cpp LIBS raycert::raycert PkgConfig::RC_GMP)
raycert_test(test_roots_polynomial SOURCES polynomial_test.cpp LIBS raycert::raycert PkgConfig::RC_GMP)
