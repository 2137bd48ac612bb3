# The domain graph: the single source of truth for which domain may use which (STYLE.md P1).
# Each entry is "<domain>: <domains it may use directly>". Domains not yet built are listed so
# that the plan is visible; `openpost_add_domain()` refuses a link the table does not allow, and
# tools/check_includes.cmake fails the test suite on an #include that crosses a forbidden edge.
set(OPENPOST_DOMAIN_GRAPH
  "core:"
  "math: core"
  "integrators: core math"
  "planet: core math"
  "atmosphere: core math"
  "vehicle: core math"
  "guidance: core math"
  "events: core math"
  "orbit: core math"
  "expressions: core"
  "auxiliary: core math planet events orbit"
  "dynamics: core math planet atmosphere vehicle guidance orbit auxiliary expressions"
  "sim: core math integrators planet atmosphere vehicle guidance events orbit auxiliary dynamics expressions"
  "input: core math integrators planet atmosphere vehicle guidance auxiliary expressions"
  "scenario: core math integrators planet atmosphere vehicle guidance events orbit auxiliary dynamics sim input expressions"
  "optimize: core math events sim input scenario expressions"
  "montecarlo: core math events sim input scenario optimize output expressions"
  "output: core math"
  "app: core math integrators planet atmosphere vehicle guidance events orbit auxiliary dynamics sim scenario optimize montecarlo input output expressions"
)

# Allowed direct dependencies of DOMAIN, into OUT_VAR.
function(openpost_allowed_deps domain out_var)
  foreach(entry IN LISTS OPENPOST_DOMAIN_GRAPH)
    string(REGEX MATCH "^([a-z]+):(.*)$" _ "${entry}")
    if(CMAKE_MATCH_1 STREQUAL domain)
      string(STRIP "${CMAKE_MATCH_2}" deps)
      separate_arguments(deps UNIX_COMMAND "${deps}")
      set(${out_var} "${deps}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "openpost: domain '${domain}' is not in OPENPOST_DOMAIN_GRAPH (cmake/Domains.cmake)")
endfunction()

# openpost_add_domain(<domain> SOURCES <files...> [DEPENDS <domains...>] [LIBS <external targets...>])
# Creates the library target openpost_<domain> with public headers in
# src/<domain>/include/openpost/<domain>/. A target sees only the headers of the domains it links,
# so a forbidden #include fails to compile as well as failing the include-graph test.
function(openpost_add_domain domain)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LIBS" ${ARGN})
  openpost_allowed_deps(${domain} allowed)
  foreach(dep IN LISTS ARG_DEPENDS)
    if(NOT dep IN_LIST allowed)
      message(FATAL_ERROR "openpost: domain '${domain}' may not depend on '${dep}' "
                          "(allowed: ${allowed}); see cmake/Domains.cmake and docs/architecture.md")
    endif()
  endforeach()
  if(ARG_SOURCES)
    add_library(openpost_${domain} STATIC ${ARG_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(openpost_${domain} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(openpost::${domain} ALIAS openpost_${domain})
  target_include_directories(openpost_${domain} ${scope}
    ${CMAKE_CURRENT_SOURCE_DIR}/include)
  list(TRANSFORM ARG_DEPENDS PREPEND "openpost_" OUTPUT_VARIABLE dep_targets)
  target_link_libraries(openpost_${domain} ${scope} ${dep_targets} ${ARG_LIBS})
  if(ARG_SOURCES)
    target_link_libraries(openpost_${domain} PRIVATE openpost_warnings)
    openpost_lto_objects(openpost_${domain})
    if(domain STREQUAL "core" OR "OpenMP::OpenMP_CXX" IN_LIST ARG_LIBS)
      openpost_precompile(openpost_${domain})
    else()
      openpost_precompile(openpost_${domain} REUSE_FROM openpost_core)
    endif()
    if("OpenMP::OpenMP_CXX" IN_LIST ARG_LIBS)
      set_property(GLOBAL APPEND PROPERTY OPENPOST_OPENMP_DOMAINS ${domain})
    endif()
    set_target_properties(openpost_${domain} PROPERTIES UNITY_BUILD ${OPENPOST_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8
                          POSITION_INDEPENDENT_CODE ${OPENPOST_PYTHON})
  endif()
endfunction()

# The domain libraries compile as unity builds (eight files to a translation unit), for build
# time only: the heavy headers are parsed once per batch, which halves their build. A file's own
# names in an anonymous namespace must therefore not collide with another's of its domain.
option(OPENPOST_UNITY_BUILD "Compile the domain libraries as unity builds" ON)

# Precompiles the heavy third-party headers nearly every file includes (Eigen through
# core/linear_algebra.hpp, fmt), for build time only: each file still includes what it uses.
# openpost_precompile(<target> [<more headers>...] | REUSE_FROM <target>): one precompiled header
# serves every target compiled alike (openpost_core's the domain libraries, tests/'s anchor the
# test programs), as building one costs as much as compiling several files; a target compiled
# with OpenMP (whose _OPENMP changes what Eigen's headers declare) needs its own.
option(OPENPOST_PRECOMPILE_HEADERS "Precompile Eigen, fmt (and GoogleTest in tests)" ON)
function(openpost_precompile target)
  cmake_parse_arguments(ARG "" "REUSE_FROM" "" ${ARGN})
  if(NOT OPENPOST_PRECOMPILE_HEADERS)
    return()
  endif()
  if(ARG_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${ARG_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <Eigen/Geometry> <fmt/format.h> <string> <vector>
                              ${ARG_UNPARSED_ARGUMENTS})
  endif()
endfunction()

# The graph as a file, one "domain: deps" per line, for tools/check_includes.cmake.
list(JOIN OPENPOST_DOMAIN_GRAPH "\n" _openpost_graph_text)
file(WRITE "${CMAKE_BINARY_DIR}/domain_graph.txt" "${_openpost_graph_text}\n")
