# End-to-end tests of the executable: scenes run as a user runs them.
seiche_add_test(NAME app_bad_input SOURCES bad_input_test.cc LIBRARIES seiche_test_common
  TIMEOUT 300)
seiche_add_test(NAME app_load_cell_static SOURCES load_cell_static_test.cc
  LIBRARIES seiche_io seiche_test_common TIMEOUT 900)
seiche_add_test(NAME app_platform_solid SOURCES platform_solid_test.cc
  LIBRARIES seiche_io seiche_test_common TIMEOUT 300)
seiche_add_test(NAME app_platform_superelement SOURCES platform_superelement_test.cc
  LIBRARIES seiche_io seiche_test_common TIMEOUT 600)
seiche_add_test(NAME app_peak_cell SOURCES peak_cell_test.cc
  LIBRARIES seiche_io seiche_test_common TIMEOUT 300)
seiche_add_test(NAME app_openmp_environment SOURCES openmp_environment_test.cc
  LIBRARIES seiche_sph seiche_test_common TIMEOUT 60)
