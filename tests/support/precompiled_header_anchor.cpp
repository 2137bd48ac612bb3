// Nothing: the target of this file builds the precompiled header the test programs share
// (tests/CMakeLists.txt, openpost_precompile in cmake/Domains.cmake).
