seiche_add_test(NAME sph_kernels SOURCES kernels_test.cc LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_cell_linked_list SOURCES cell_linked_list_test.cc LIBRARIES seiche_sph
  TIMEOUT 60)
seiche_add_test(NAME sph_bad_input SOURCES bad_input_test.cc LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_rigid_body SOURCES rigid_body_test.cc LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_hydrostatic_tank SOURCES hydrostatic_tank_test.cc LIBRARIES seiche_sph
  TIMEOUT 300)
set_tests_properties(sph_hydrostatic_tank PROPERTIES ENVIRONMENT
  "GTEST_FILTER=HydrostaticTank.*;OMP_NUM_THREADS=2")
seiche_add_test(NAME sph_hydrostatic_tank_long SOURCES hydrostatic_tank_test.cc
  LIBRARIES seiche_sph LABELS validation TIMEOUT 1800)
set_tests_properties(sph_hydrostatic_tank_long PROPERTIES ENVIRONMENT
  "GTEST_FILTER=HydrostaticTankLong.*;OMP_NUM_THREADS=2")
seiche_add_test(NAME sph_dam_break SOURCES dam_break_test.cc LIBRARIES seiche_sph TIMEOUT 300)
