raycert_test(test_scene_io SOURCES scene_io_test.cpp LIBS raycert::exact)
target_compile_definitions(test_scene_io PRIVATE RAYCERT_SCENE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
raycert_test(test_csg SOURCES csg_test.cpp LIBS raycert::exact)
raycert_test(test_scene_index SOURCES scene_index_test.cpp LIBS raycert::exact raycert_sets)
raycert_test(test_batch SOURCES batch_test.cpp LIBS raycert::exact raycert_sets)
raycert_test(test_output_file SOURCES output_file_test.cpp LIBS raycert::raycert)
# linked with raycert::raycert only: fast and robust need no CGAL
raycert_test(test_floating_trace SOURCES floating_trace_test.cpp LIBS raycert::raycert)
target_compile_definitions(test_floating_trace PRIVATE RAYCERT_SCENE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The raycert command on the files under data/: every tier gives the hand-checked answers
# (the scene is axis-aligned, so every hit is exact in every tier); bad input exits with 2.
if(TARGET raycert_cli)
  set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set(work ${CMAKE_CURRENT_BINARY_DIR})
  set(check ${CMAKE_COMMAND} -DCOMMAND=$<TARGET_FILE:raycert_cli>)
  set(script -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  set(trace_small "trace|--scene|${data}/small.json|--rays|${data}/small.csv")

  foreach(tier fast robust certified exact)
    set(stderr_check "")
    if(tier STREQUAL "certified")
      set(stderr_check "-DEXPECT_STDERR=certified: [0-9]+ of 5 rays fell back to exact")
    endif()
    add_test(NAME scene.cli_trace_first_${tier}
      COMMAND ${check} "-DARGS=${trace_small}|--tier|${tier}|--outputs|t,point,normal,uv|--out|${work}/hits_${tier}.csv"
              -DEXPECT_EXIT=0 -DOUT=${work}/hits_${tier}.csv -DEXPECT_OUT=${data}/expected_hits.csv
              ${stderr_check} ${script})
    add_test(NAME scene.cli_trace_all_${tier}
      COMMAND ${check} "-DARGS=${trace_small}|--tier|${tier}|--mode|all"
              -DEXPECT_EXIT=0 -DEXPECT_STDOUT=${data}/expected_events.csv ${stderr_check} ${script})
  endforeach()

  # A spindle torus (minor > major) is read, traced and flagged as self-intersecting.
  add_test(NAME scene.cli_spindle_torus_flagged
    COMMAND ${check} "-DARGS=trace|--scene|${data}/every_polynomial.json|--rays|${data}/every_polynomial.csv|--tier|fast"
            -DEXPECT_EXIT=0 "-DEXPECT_STDERR=object 'spindle' is a spindle torus" ${script})

  # An implicit surface that is zero along the whole ray: the search ends at its work limit,
  # the answer is undecided (hit u) and the command names the limit.
  add_test(NAME scene.cli_implicit_work_limit_named
    COMMAND ${check} "-DARGS=trace|--scene|${data}/work_limit.json|--rays|${data}/work_limit.csv|--tier|robust"
            -DEXPECT_EXIT=0 "-DEXPECT_STDERR=reached its work limit .20000 interval evaluations per ray. 1 times" ${script})

  # Every planar type, transforms and an OBJ mesh: every tier runs; certified writes
  # exactly what exact writes (points and t's; normals are "within a bound" in certified,
  # so they are compared in the gtest, not here).
  foreach(every planar quadric polynomial implicit)
  set(trace_every "trace|--scene|${data}/every_${every}.json|--rays|${data}/every_${every}.csv")
  foreach(mode first all)
    if(mode STREQUAL "all")
      set(outs t)  # events carry t only
    else()
      set(outs t,point)
    endif()
    add_test(NAME scene.cli_every_${every}_${mode}_exact
      COMMAND ${check} "-DARGS=${trace_every}|--tier|exact|--mode|${mode}|--outputs|${outs}|--out|${work}/every_${every}_${mode}_exact.csv"
              -DEXPECT_EXIT=0 ${script})
    set_tests_properties(scene.cli_every_${every}_${mode}_exact PROPERTIES FIXTURES_SETUP every_${every}_${mode})
    add_test(NAME scene.cli_every_${every}_${mode}_certified
      COMMAND ${check} "-DARGS=${trace_every}|--tier|certified|--mode|${mode}|--outputs|${outs}|--out|${work}/every_${every}_${mode}_certified.csv"
              -DEXPECT_EXIT=0 -DOUT=${work}/every_${every}_${mode}_certified.csv -DEXPECT_OUT=${work}/every_${every}_${mode}_exact.csv
              ${script})
    set_tests_properties(scene.cli_every_${every}_${mode}_certified PROPERTIES FIXTURES_REQUIRED every_${every}_${mode})
    # fast and robust promise no classification: every ray answered, in order (mode
    # first); robust's t within its bound is checked in test_scene_io (scene_io_every)
    foreach(tier fast robust)
      if(mode STREQUAL "first")
        add_test(NAME scene.cli_every_${every}_${mode}_${tier}
          COMMAND ${check} "-DARGS=${trace_every}|--tier|${tier}|--mode|${mode}|--outputs|${outs}|--out|${work}/every_${every}_${mode}_${tier}.csv"
                  -DEXPECT_EXIT=0 -DOUT=${work}/every_${every}_${mode}_${tier}.csv
                  -DEXPECT_SAME_RAYS_AS=${work}/every_${every}_${mode}_exact.csv ${script})
        set_tests_properties(scene.cli_every_${every}_${mode}_${tier} PROPERTIES FIXTURES_REQUIRED every_${every}_${mode})
      else()
        add_test(NAME scene.cli_every_${every}_${mode}_${tier}
          COMMAND ${check} "-DARGS=${trace_every}|--tier|${tier}|--mode|${mode}|--outputs|${outs}" -DEXPECT_EXIT=0 ${script})
      endif()
    endforeach()
  endforeach()
  endforeach()

  # The CSG example a user starts from (examples/csg): certified writes what exact writes,
  # in mode first (t, point) and mode all; fast answers every ray in order.
  set(trace_csg "trace|--scene|${PROJECT_SOURCE_DIR}/examples/csg/drilled_block.json|--rays|${PROJECT_SOURCE_DIR}/examples/csg/rays.csv")
  foreach(mode first all)
    set(outs t)
    if(mode STREQUAL "first")
      set(outs t,point)
    endif()
    add_test(NAME scene.cli_csg_example_${mode}_exact
      COMMAND ${check} "-DARGS=${trace_csg}|--tier|exact|--mode|${mode}|--outputs|${outs}|--out|${work}/csg_${mode}_exact.csv"
              -DEXPECT_EXIT=0 ${script})
    set_tests_properties(scene.cli_csg_example_${mode}_exact PROPERTIES FIXTURES_SETUP csg_${mode})
    add_test(NAME scene.cli_csg_example_${mode}_certified
      COMMAND ${check} "-DARGS=${trace_csg}|--tier|certified|--mode|${mode}|--outputs|${outs}|--out|${work}/csg_${mode}_certified.csv"
              -DEXPECT_EXIT=0 -DOUT=${work}/csg_${mode}_certified.csv -DEXPECT_OUT=${work}/csg_${mode}_exact.csv
              "-DEXPECT_STDERR=certified: [0-9]+ of 12 rays fell back to exact" ${script})
    set_tests_properties(scene.cli_csg_example_${mode}_certified PROPERTIES FIXTURES_REQUIRED csg_${mode})
  endforeach()
  add_test(NAME scene.cli_csg_example_first_fast
    COMMAND ${check} "-DARGS=${trace_csg}|--tier|fast|--outputs|t,point,normal|--out|${work}/csg_first_fast.csv"
            -DEXPECT_EXIT=0 -DOUT=${work}/csg_first_fast.csv -DEXPECT_SAME_RAYS_AS=${work}/csg_first_exact.csv ${script})
  set_tests_properties(scene.cli_csg_example_first_fast PROPERTIES FIXTURES_REQUIRED csg_first)

  add_test(NAME scene.cli_bad_scene
    COMMAND ${check} "-DARGS=trace|--scene|${data}/bad_scene.json|--rays|${data}/small.csv|--tier|exact"
            -DEXPECT_EXIT=2 "-DEXPECT_STDERR=bad_scene.json:6:30: objects\\[1\\]\\.vertices\\[1\\]: expected 3 numbers"
            ${script})
  add_test(NAME scene.cli_bad_rays_removes_partial_output
    COMMAND ${check} "-DARGS=trace|--scene|${data}/small.json|--rays|${data}/bad_rays.csv|--tier|robust|--out|${work}/partial.csv"
            -DEXPECT_EXIT=2 "-DEXPECT_STDERR=bad_rays.csv:4: dz: not a number 'abc'"
            -DEXPECT_NO_FILE=${work}/partial.csv ${script})
  add_test(NAME scene.cli_missing_file
    COMMAND ${check} "-DARGS=trace|--scene|${data}/no_such.json|--rays|${data}/small.csv|--tier|fast"
            -DEXPECT_EXIT=2 "-DEXPECT_STDERR=no_such.json: cannot open" ${script})
  add_test(NAME scene.cli_bad_tier
    COMMAND ${check} "-DARGS=${trace_small}|--tier|fastest" -DEXPECT_EXIT=2 "-DEXPECT_STDERR=--tier: unknown tier"
            ${script})
  add_test(NAME scene.cli_bad_mode
    COMMAND ${check} "-DARGS=${trace_small}|--tier|fast|--mode|nearest" -DEXPECT_EXIT=2
            "-DEXPECT_STDERR=--mode: unknown mode" ${script})
  add_test(NAME scene.cli_bad_outputs
    COMMAND ${check} "-DARGS=${trace_small}|--tier|fast|--outputs|t,colour" -DEXPECT_EXIT=2
            "-DEXPECT_STDERR=--outputs: unknown output 'colour'" ${script})
  add_test(NAME scene.cli_missing_option
    COMMAND ${check} "-DARGS=trace|--rays|${data}/small.csv|--tier|fast" -DEXPECT_EXIT=2
            "-DEXPECT_STDERR=--scene is required" ${script})
  add_test(NAME scene.cli_no_subcommand COMMAND ${check} "-DARGS=" -DEXPECT_EXIT=2 ${script})
  add_test(NAME scene.cli_unknown_argument
    COMMAND ${check} "-DARGS=${trace_small}|--tier|fast|--frobnicate" -DEXPECT_EXIT=2 ${script})
  add_test(NAME scene.cli_help COMMAND ${check} "-DARGS=trace|--help" -DEXPECT_EXIT=0 ${script})
  # output = input refused, failed and interrupted runs leave old files, FIFOs stay FIFOs
  add_test(NAME scene.cli_output_files
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_files.sh $<TARGET_FILE:raycert_cli> ${data} ${work}/output_files)
endif()
