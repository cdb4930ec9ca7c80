# Tests of the FE module: analytic validation of ElasticityProblem (validation.md §4) and its
# input checks. Each problem is its own executable (deal.II translation units are heavy).
# Labelled `validation`: the finer convergence series, outside the default run.
add_library(seiche_fe_test_main STATIC main_with_mpi.cc)
target_link_libraries(seiche_fe_test_main PUBLIC GTest::gtest)
seiche_deal_ii_target(seiche_fe_test_main)

seiche_add_test(NAME fe_bad_input SOURCES bad_input.cc
  LIBRARIES seiche_fe MAIN seiche_fe_test_main DEAL_II TIMEOUT 60)

seiche_add_test(NAME fe_cantilever_timoshenko SOURCES cantilever_timoshenko.cc
  LIBRARIES seiche_fe MAIN seiche_fe_test_main DEAL_II TIMEOUT 120)

seiche_add_test(NAME fe_lame_cylinder SOURCES lame_cylinder.cc
  LIBRARIES seiche_fe MAIN seiche_fe_test_main DEAL_II TIMEOUT 60)
