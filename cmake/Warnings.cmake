# Warnings are errors in every build of OpenPOST's own code. (-Wnull-dereference is not used: at
# -O3 GCC 12 reports it inside libstdc++'s inlined stream buffers, where no null can occur.)
add_library(openpost_warnings INTERFACE)
target_compile_options(openpost_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wdouble-promotion
  -Wimplicit-fallthrough -Werror)
# GCC 12 at -O3 reports -Wrestrict, and with precompiled headers also -Wstringop-overflow, on
# libstdc++'s own std::string assignment of a short literal (false positives: GCC bug 105329;
# gone in GCC 13); only those checks are turned off, only there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(openpost_warnings INTERFACE -Wno-restrict -Wno-stringop-overflow)
endif()
