# openpost_add_unit_tests(<domain> <sources...>): one GoogleTest program per domain.
function(openpost_add_unit_tests domain)
  set(target openpost_${domain}_tests)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE openpost_${domain} openpost_warnings GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${target} TEST_PREFIX "${domain}." DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit/core)
add_subdirectory(unit/math)
add_subdirectory(unit/input)
add_subdirectory(unit/output)
add_subdirectory(tools)
add_subdirectory(fuzz)
