# Tests of the FE module: analytic validation of ElasticityProblem (doc/validation.md §4) and its
# input checks. Each problem is its own executable (deal.II translation units are heavy).
# The `validation`-labelled *_fine tests rerun them on finer meshes, outside the default run.
seiche_add_test(NAME fe_bad_input SOURCES bad_input_test.cc
  LIBRARIES seiche_fe MAIN seiche_test_main_mpi DEAL_II TIMEOUT 60)

seiche_add_test(NAME fe_cantilever_timoshenko SOURCES cantilever_timoshenko_test.cc
  LIBRARIES seiche_fe seiche_test_common MAIN seiche_test_main_mpi DEAL_II TIMEOUT 120)

seiche_add_test(NAME fe_lame_cylinder SOURCES lame_cylinder_test.cc
  LIBRARIES seiche_fe MAIN seiche_test_main_mpi DEAL_II TIMEOUT 60)

seiche_add_test(NAME fe_kirsch_plate SOURCES kirsch_plate_test.cc
  LIBRARIES seiche_fe MAIN seiche_test_main_mpi DEAL_II TIMEOUT 120)

seiche_add_test(NAME fe_nafems_le1 SOURCES nafems_le1_test.cc
  LIBRARIES seiche_fe MAIN seiche_test_main_mpi DEAL_II TIMEOUT 60)

# <name>_fine: the same test on finer meshes (SEICHE_FE_FINE=1), outside the default run.
function(seiche_fe_fine_test name timeout)
  add_test(NAME ${name}_fine COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name}_fine PROPERTIES TIMEOUT ${timeout} LABELS validation
    ENVIRONMENT "SEICHE_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=2;SEICHE_FE_FINE=1")
endfunction()
seiche_fe_fine_test(fe_cantilever_timoshenko 900)
seiche_fe_fine_test(fe_kirsch_plate 300)
seiche_fe_fine_test(fe_nafems_le1 300)

seiche_add_test(NAME fe_gmsh_mesh SOURCES gmsh_mesh_test.cc
  LIBRARIES seiche_fe MAIN seiche_test_main_mpi DEAL_II TIMEOUT 60)

seiche_add_test(NAME fe_rigid_coupling SOURCES rigid_coupling_test.cc
  LIBRARIES seiche_fe MAIN seiche_test_main_mpi DEAL_II TIMEOUT 300)

seiche_add_test(NAME fe_stress_focused_mesh SOURCES stress_focused_mesh_test.cc
  LIBRARIES seiche_fe seiche_test_common MAIN seiche_test_main_mpi DEAL_II TIMEOUT 120)
