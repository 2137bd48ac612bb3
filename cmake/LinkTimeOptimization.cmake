# Link-time optimization (LTO) of the Release build, for the programs whose speed users see.
#
# The equations of motion call across the domain libraries at every derivative (steering,
# frames, tables, propulsion, aerodynamics): optimizing the program as a whole at link time lets
# GCC inline those calls and keep their results in registers, which makes the 600 s ascent
# benchmark about 6 % faster (docs/simulation.md section 7). A whole-program link costs tens of seconds on
# two cores, so only the `openpost` program and the trajectory benchmark take one. The domain
# libraries' objects carry GCC's intermediate code and ordinary machine code both
# (-ffat-lto-objects): every other program (the tests, the other benchmarks, docgen) links the
# machine code as it would without LTO (-fno-lto).
include(CheckIPOSupported)
set(openpost_lto_default OFF)
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  check_ipo_supported(RESULT openpost_lto_default LANGUAGES CXX)
endif()
option(OPENPOST_LTO
       "Optimize the openpost program and the trajectory benchmark at link time (GCC; ON by default in Release builds)"
       ${openpost_lto_default})

# The objects of a domain library, ready for either kind of link.
function(openpost_lto_objects target)
  if(OPENPOST_LTO)
    target_compile_options(${target} PRIVATE -flto=auto -ffat-lto-objects)
  endif()
endfunction()

# openpost_link_mode(<executable> WHOLE_PROGRAM | PLAIN): an LTO link, or an ordinary one.
function(openpost_link_mode target mode)
  if(NOT OPENPOST_LTO)
    return()
  endif()
  if(mode STREQUAL "WHOLE_PROGRAM")
    target_compile_options(${target} PRIVATE -flto=auto)
    target_link_options(${target} PRIVATE -flto=auto)
  elseif(mode STREQUAL "PLAIN")
    target_link_options(${target} PRIVATE -fno-lto)
  else()
    message(FATAL_ERROR "openpost_link_mode: WHOLE_PROGRAM or PLAIN, not '${mode}'")
  endif()
endfunction()
