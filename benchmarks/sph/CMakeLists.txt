# Run by hand (README.md):
#   ./sph_throughput [csv] [steps] [max threads] [scenes]   particle-steps/s, 1..max threads
#   ./sph_dam_break_convergence [csv]             front error and run time against dx
#   ./sph_stability_sweep [csv] [sway periods]    CFL, c0, alpha sweeps; long resonant sway
#   ./sph_pair_precision [csv], ./sph_pair_precision_double [csv]   float against double pairs
#   ./sph_free_sloshing_period [csv] [t] [dx:a0[:DBC|mDBC]]  free mode-1 period against dx, amplitude, walls
#   ./sph_time_step_accuracy [csv] [cfl ...]      accuracy and time to solution against CFL
#   ./sph_smoothing_length_3d [csv] [still_water|forced_sway] [dx] [settle] [coefh ...]
#                                                 3-D accuracy and cost against h/dx
#   ./sloshing_convergence.py seiche out dx...    resonant sway P1 / force against dx, run time
foreach(program sph_throughput sph_dam_break_convergence sph_stability_sweep sph_pair_precision
    sph_free_sloshing_period sph_time_step_accuracy sph_smoothing_length_3d)
  add_executable(${program} ${program}.cc)
  target_link_libraries(${program} PRIVATE seiche_sph seiche_io)
  # The published references the tests use (tests/sph/sph_references.h).
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
endforeach()

# The sph library again with the pair arithmetic in double, for the accuracy and speed
# comparison only (SEICHE_SPH_DOUBLE_PAIRS changes private member types: never link it with
# seiche_sph).
get_target_property(_sph_sources seiche_sph SOURCES)
get_target_property(_sph_dir seiche_sph SOURCE_DIR)
list(TRANSFORM _sph_sources PREPEND ${_sph_dir}/)
seiche_add_module(sph_double_pairs SOURCES ${_sph_sources}
  DEPENDS Eigen3::Eigen OpenMP::OpenMP_CXX NATIVE)
target_compile_definitions(seiche_sph_double_pairs PUBLIC SEICHE_SPH_DOUBLE_PAIRS)
foreach(program sph_throughput sph_pair_precision)
  add_executable(${program}_double ${program}.cc)
  target_link_libraries(${program}_double PRIVATE seiche_sph_double_pairs)
  target_include_directories(${program}_double PRIVATE ${PROJECT_SOURCE_DIR}/tests/sph)
endforeach()
