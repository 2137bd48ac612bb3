configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/openpost/app/version.hpp @ONLY)

add_executable(openpost
  main.cpp
  commands.cpp)
target_include_directories(openpost PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(openpost PRIVATE openpost_core openpost_warnings CLI11::CLI11 fmt::fmt)
