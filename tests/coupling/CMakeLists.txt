seiche_add_test(NAME coupling_heave_spring SOURCES heave_spring_test.cc LIBRARIES seiche_coupling
  TIMEOUT 300)
seiche_add_test(NAME coupling_rig SOURCES rig_test.cc LIBRARIES seiche_coupling seiche_rig seiche_test_common
  TIMEOUT 300)
seiche_add_test(NAME coupling_bad_input SOURCES bad_input_test.cc
  LIBRARIES seiche_coupling seiche_test_common TIMEOUT 120)
seiche_add_test(NAME coupling_platform_fluid_scene SOURCES platform_fluid_scene_test.cc
  LIBRARIES seiche_io seiche_test_common TIMEOUT 900)
seiche_add_test(NAME coupling_moderate_sway SOURCES moderate_sway_test.cc LIBRARIES seiche_coupling seiche_rig seiche_test_common
  LABELS validation TIMEOUT 7200)
