# End-to-end tests of the executable: scenes run as a user runs them.
seiche_add_test(NAME app_bad_input SOURCES test_bad_input.cc TIMEOUT 300)
seiche_add_test(NAME app_load_cell_static SOURCES test_load_cell_static.cc
  LIBRARIES seiche_io TIMEOUT 900)
seiche_add_test(NAME app_platform_solid SOURCES test_platform_solid.cc LIBRARIES seiche_io TIMEOUT 300)
seiche_add_test(NAME app_platform_superelement SOURCES test_platform_superelement.cc
  LIBRARIES seiche_io TIMEOUT 600)
