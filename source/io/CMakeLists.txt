add_library(seiche_io STATIC
  atomic_file.cc
  csv_writer.cc
  markdown_report.cc
  output_directory.cc
  point_cloud_vtu.cc
  progress_display.cc
  summary_json.cc)
target_include_directories(seiche_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(seiche_io PUBLIC nlohmann_json::nlohmann_json)
seiche_deal_ii_target(seiche_io)
