# The raycert Python module (pybind11, Debian's pybind11-dev): python/raycert*.so.
# Built for the system Python (/usr/bin/python3, where Debian's python3-numpy lives) unless
# Python_EXECUTABLE says otherwise.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "raycert: pybind11 or the Python headers not found (pybind11-dev, python3-dev): no Python module")
  return()
endif()
pybind11_add_module(raycert_py raycert_py.cpp)
set_target_properties(raycert_py PROPERTIES OUTPUT_NAME raycert)
target_link_libraries(raycert_py PRIVATE raycert_validate raycert::exact)
set(RAYCERT_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where the Python module is installed, relative to the prefix")
install(TARGETS raycert_py LIBRARY DESTINATION ${RAYCERT_PYTHON_INSTALL_DIR})

# The module's tests and the NumPy example (plain Python, unittest), where NumPy is.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE raycert_no_numpy OUTPUT_QUIET ERROR_QUIET)
if(RAYCERT_BUILD_TESTS AND raycert_no_numpy EQUAL 0)
  add_test(NAME python_module COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/test_raycert.py)
  add_test(NAME python_example_numpy_sphere
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python_validate/numpy_sphere.py
                   --rays 2000 --check)
  set_tests_properties(python_module python_example_numpy_sphere PROPERTIES
                       ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:raycert_py>" TIMEOUT 300)
elseif(RAYCERT_BUILD_TESTS)
  message(STATUS "raycert: NumPy not found for ${Python_EXECUTABLE} (python3-numpy): the Python tests are not run")
endif()
