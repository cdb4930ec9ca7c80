seiche_add_test(NAME sph_kernels SOURCES kernels_test.cc LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_cell_linked_list SOURCES cell_linked_list_test.cc LIBRARIES seiche_sph
  TIMEOUT 60)
seiche_add_test(NAME sph_bad_input SOURCES bad_input_test.cc LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_rigid_body SOURCES rigid_body_test.cc LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_hydrostatic_tank SOURCES hydrostatic_tank_test.cc LIBRARIES seiche_sph
  TIMEOUT 600)
seiche_add_test(NAME sph_accelerated_tank SOURCES accelerated_tank_test.cc LIBRARIES seiche_sph
  TIMEOUT 120)
seiche_add_test(NAME sph_dam_break SOURCES dam_break_test.cc LIBRARIES seiche_sph TIMEOUT 300)
seiche_add_test(NAME sph_dam_break_fine SOURCES dam_break_fine_test.cc LIBRARIES seiche_sph
  LABELS validation TIMEOUT 1800)
seiche_add_test(NAME sph_sloshing SOURCES sloshing_test.cc LIBRARIES seiche_sph
  LABELS validation TIMEOUT 3600)
if(TARGET seiche)
  seiche_add_test(NAME sph_scenes SOURCES scenes_test.cc LIBRARIES seiche_io seiche_sph
    TIMEOUT 600)
endif()
seiche_add_test(NAME sph_resonant_sway_stress SOURCES resonant_sway_stress_test.cc
  LIBRARIES seiche_sph LABELS stress TIMEOUT 7200)
seiche_add_test(NAME sph_particle_exclusion SOURCES particle_exclusion_test.cc
  LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_thread_count_tuner SOURCES thread_count_tuner_test.cc
  LIBRARIES seiche_sph TIMEOUT 60)
seiche_add_test(NAME sph_thread_independence SOURCES thread_independence_test.cc
  LIBRARIES seiche_sph TIMEOUT 300)
seiche_add_test(NAME sph_modified_dynamic_boundary SOURCES modified_dynamic_boundary_test.cc
  LIBRARIES seiche_sph TIMEOUT 300)
seiche_add_test(NAME sph_oscillation_fit SOURCES oscillation_fit_test.cc LIBRARIES seiche_sph
  TIMEOUT 60)
seiche_add_test(NAME sph_forced_sway SOURCES forced_sway_test.cc LIBRARIES seiche_sph
  LABELS validation TIMEOUT 1800)
