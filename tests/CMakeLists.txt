# The test programs link the domain libraries' ordinary machine code, never a whole-program
# optimization (cmake/LinkTimeOptimization.cmake).
if(OPENPOST_LTO)
  add_link_options(-fno-lto)
endif()

# The test programs share one precompiled header (GoogleTest, Eigen, fmt), built once here.
add_library(openpost_test_pch OBJECT support/precompiled_header_anchor.cpp)
target_link_libraries(openpost_test_pch PRIVATE openpost_core openpost_warnings GTest::gtest GTest::gmock)
openpost_precompile(openpost_test_pch <gtest/gtest.h>)

# openpost_add_unit_tests(<domain> [LINK <libraries...> SOURCES] <sources...>): one GoogleTest program per
# domain; LINK names the libraries of the domains above it that its tests also use (linked first:
# GNU ld with fat LTO objects loads an archive member twice when a library it depends on comes
# after it and before its second mention).
function(openpost_add_unit_tests domain)
  cmake_parse_arguments(ARG "" "" "LINK;SOURCES" ${ARGN})
  set(target openpost_${domain}_tests)
  add_executable(${target} ${ARG_SOURCES} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PRIVATE ${ARG_LINK} openpost_${domain} openpost_warnings GTest::gtest_main GTest::gmock)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  get_property(openmp_domains GLOBAL PROPERTY OPENPOST_OPENMP_DOMAINS)
  if(domain IN_LIST openmp_domains)
    openpost_precompile(${target} <gtest/gtest.h>)
  else()
    openpost_precompile(${target} REUSE_FROM openpost_test_pch)
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${domain}." DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit/core)
add_subdirectory(unit/math)
add_subdirectory(unit/integrators)
add_subdirectory(unit/planet)
add_subdirectory(unit/atmosphere)
add_subdirectory(unit/orbit)
add_subdirectory(unit/expressions)
add_subdirectory(unit/auxiliary)
add_subdirectory(unit/events)
add_subdirectory(unit/vehicle)
add_subdirectory(unit/guidance)
add_subdirectory(unit/dynamics)
add_subdirectory(unit/sim)
add_subdirectory(unit/scenario)
add_subdirectory(unit/input)
add_subdirectory(unit/output)
add_subdirectory(unit/optimize)
add_subdirectory(unit/montecarlo)
add_subdirectory(unit/app)
add_subdirectory(tools)
add_subdirectory(fuzz)
add_subdirectory(validation)
