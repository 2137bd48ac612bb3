# The Python package `openpost` (docs/python.md): the pure-Python modules of openpost/ and the
# extension module openpost._openpost (bindings/, pybind11), assembled in <build>/python/openpost,
# so that `PYTHONPATH=<build>/python /usr/bin/python3 -c "import openpost"` works after a build,
# and installed by `cmake --install` into <prefix>/lib/python3/dist-packages.

set(OPENPOST_PYTHON_DIR ${OPENPOST_PYTHON_BUILD_DIR})

pybind11_add_module(_openpost MODULE NO_EXTRAS
  bindings/module.cpp
  bindings/dictionary.cpp)
target_link_libraries(_openpost PRIVATE openpost_app openpost_warnings fmt::fmt)
set_target_properties(_openpost PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${OPENPOST_PYTHON_DIR}/openpost)
openpost_link_mode(_openpost PLAIN)

# The pure-Python modules beside it (copied at each build, so an edit is seen without configuring).
file(GLOB openpost_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openpost/*.py)
add_custom_target(openpost_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${OPENPOST_PYTHON_DIR}/openpost
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${openpost_python_sources} ${OPENPOST_PYTHON_DIR}/openpost/
  COMMENT "Python package openpost in ${OPENPOST_PYTHON_DIR}")
add_dependencies(_openpost openpost_python_files)

install(TARGETS _openpost LIBRARY DESTINATION lib/python3/dist-packages/openpost)
install(FILES ${openpost_python_sources} DESTINATION lib/python3/dist-packages/openpost)

# The package's tests (pytest, Debian's python3-pytest): one ctest per file of tests/, so that
# ctest runs them beside the others. OPENPOST_EXE is the program the tests compare against;
# OPENPOST_TEST_ARTIFACTS keeps what a person looks at after a run (the report's screenshots).
if(OPENPOST_BUILD_TESTS)
  file(GLOB openpost_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS openpost_python_tests)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(python.${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${OPENPOST_PYTHON_DIR};OPENPOST_EXE=$<TARGET_FILE:openpost>;OPENPOST_TEST_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts;MPLBACKEND=Agg"
      TIMEOUT 600)
  endforeach()
endif()
