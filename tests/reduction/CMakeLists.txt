# Tests of the Craig–Bampton reduction (validation.md §5) and of the superelement file.
add_library(seiche_reduction_test_main STATIC main_with_mpi.cc)
target_link_libraries(seiche_reduction_test_main PUBLIC GTest::gtest)
seiche_deal_ii_target(seiche_reduction_test_main)

seiche_add_test(NAME reduction_craig_bampton SOURCES craig_bampton_test.cc
  LIBRARIES seiche_reduction_test_main seiche_reduction DEAL_II TIMEOUT 300)

seiche_add_test(NAME reduction_superelement_file SOURCES superelement_file_test.cc
  LIBRARIES seiche_io TIMEOUT 60)
