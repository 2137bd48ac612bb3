configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/openpost/app/version.hpp @ONLY)
configure_file(python_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/openpost/app/python_paths.hpp @ONLY)

# The commands, as a library: the executable's main and the Python package (python/) call them.
add_library(openpost_app STATIC
  commands.cpp
  deck_session.cpp
  deck_summary.cpp
  peak_help.cpp
  interrupt.cpp
  run_trajectory.cpp
  trajectory_outputs.cpp
  monte_outputs.cpp
  run_search.cpp
  run_monte.cpp
  ranks.cpp
  python_tools.cpp)
target_include_directories(openpost_app PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(openpost_app PUBLIC openpost_core openpost_input openpost_sim openpost_scenario openpost_optimize
                      openpost_montecarlo openpost_output fmt::fmt PRIVATE openpost_warnings)
openpost_lto_objects(openpost_app)
set_target_properties(openpost_app PROPERTIES POSITION_INDEPENDENT_CODE ${OPENPOST_PYTHON})
# Its users compile with OpenMP (through montecarlo): its tests need their own precompiled header.
set_property(GLOBAL APPEND PROPERTY OPENPOST_OPENMP_DOMAINS app)
# MPI (ranks.hpp): part of the normal build when Debian's OpenMPI is installed (scripts/install-deps).
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_compile_definitions(openpost_app PRIVATE OPENPOST_WITH_MPI)
  target_link_libraries(openpost_app PUBLIC MPI::MPI_CXX)
endif()

add_executable(openpost main.cpp)
target_link_libraries(openpost PRIVATE openpost_app openpost_warnings CLI11::CLI11 fmt::fmt)
openpost_link_mode(openpost WHOLE_PROGRAM)

# The reference pages of docs/ come from the program's own tables. `cmake --build <dir> --target docs`
# rewrites them in the source tree; the test docs.up_to_date fails when they are stale.
add_executable(openpost_docgen
  docgen.cpp
  reference_docs.cpp
  peak_help.cpp)
target_link_libraries(openpost_docgen PRIVATE openpost_core openpost_math openpost_planet openpost_atmosphere openpost_integrators
                      openpost_vehicle openpost_orbit openpost_dynamics openpost_events openpost_sim openpost_scenario openpost_input openpost_output
                      openpost_warnings fmt::fmt)
openpost_link_mode(openpost_docgen PLAIN)
add_custom_target(docs
  COMMAND openpost_docgen ${PROJECT_SOURCE_DIR}/docs
  COMMENT "Writing docs/deck-reference.md, docs/variables.md, docs/messages.md")
