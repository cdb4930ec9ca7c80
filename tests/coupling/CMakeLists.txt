seiche_add_test(NAME coupling_heave_spring SOURCES heave_spring_test.cc LIBRARIES seiche_coupling
  TIMEOUT 300)
seiche_add_test(NAME coupling_rig SOURCES coupled_rig_test.cc LIBRARIES seiche_coupling TIMEOUT 300)
seiche_add_test(NAME coupling_bad_input SOURCES bad_input_test.cc LIBRARIES seiche_coupling
  TIMEOUT 120)
