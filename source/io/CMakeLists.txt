add_library(seiche_io STATIC
  atomic_file.cc
  csv_writer.cc
  markdown_report.cc
  output_directory.cc
  point_cloud_vtu.cc
  progress_display.cc
  summary_json.cc
  superelement_file.cc)
target_include_directories(seiche_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(seiche_io PUBLIC nlohmann_json::nlohmann_json)
seiche_deal_ii_target(seiche_io)
# The superelement reader/writer uses the HDF5 C API of the OpenMPI build that deal.II links
# (HDF5_PREFER_PARALLEL), whose headers include mpi.h.
target_include_directories(seiche_io PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(seiche_io PUBLIC ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} MPI::MPI_C Eigen3::Eigen)
