raycert_test(test_intersect_fast SOURCES fast_test.cpp opcount_test.cpp LIBS raycert::raycert)
raycert_test(test_intersect_tiers SOURCES exact_test.cpp robust_test.cpp certified_test.cpp bad_input_test.cpp
                     polyhedral_test.cpp transform_test.cpp far_origin_test.cpp
             LIBS raycert::exact raycert_sets)
raycert_test(test_intersect_mesh SOURCES mesh_test.cpp mesh_io_test.cpp bvh_test.cpp line_filter_test.cpp LIBS raycert::exact raycert_sets)
raycert_test(test_intersect_polygon SOURCES polygon_test.cpp LIBS raycert::exact)
raycert_test(test_intersect_quadric SOURCES quadric_exact_test.cpp quadric_test.cpp LIBS raycert::exact)
raycert_test(test_intersect_capped SOURCES capped_test.cpp LIBS raycert::exact)
# Each primitive's typed test over the four tiers (four_tiers.h); polygon, mesh and quadric
# have theirs in the test files above.
raycert_test(test_intersect_primitives
             SOURCES plane_test.cpp triangle_test.cpp parallelogram_test.cpp parallel_planes_test.cpp
                     convex_polyhedron_test.cpp box_test.cpp sphere_test.cpp cylinder_test.cpp cone_test.cpp
             LIBS raycert::exact)
# The torus, the algebraic surface, the surface of revolution and the implicit surface: typed four-tier tests, hard cases known by hand, and
# every ray of their fuzz sets (certified against exact).
raycert_test(test_intersect_polynomial SOURCES torus_test.cpp algebraic_test.cpp algebraic_number_test.cpp revolution_test.cpp implicit_test.cpp
             LIBS raycert::exact raycert_sets)
raycert_test(test_peers SOURCES peers_test.cpp LIBS raycert::exact)
