openpost_add_domain(output
  SOURCES
    atomic_file.cpp
    columns.cpp
    trajectory_csv.cpp
    run_summary.cpp
    iterations_csv.cpp
    output_folder.cpp
    samples_csv.cpp
    statistics_json.cpp
  DEPENDS core math
  LIBS nlohmann_json::nlohmann_json fmt::fmt)
