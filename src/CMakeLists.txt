add_subdirectory(core)
add_subdirectory(math)
add_subdirectory(input)
add_subdirectory(app)
