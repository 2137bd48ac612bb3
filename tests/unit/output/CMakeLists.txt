openpost_add_unit_tests(output
  atomic_file_test.cpp
  output_folder_test.cpp
  trajectory_csv_test.cpp
  run_summary_test.cpp
  # angles printed in their ranges
  printed_angles_test.cpp
)
target_link_libraries(openpost_output_tests PRIVATE nlohmann_json::nlohmann_json)
