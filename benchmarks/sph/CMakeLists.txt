# Run by hand (README.md):
#   ./sph_throughput [csv] [steps] [max threads]   particle-steps/s, 1..max threads
#   ./sph_dam_break_convergence [csv]             front error and run time against dx
#   ./sph_stability_sweep [csv] [sway periods]    CFL, c0, alpha sweeps; long resonant sway
foreach(program sph_throughput sph_dam_break_convergence sph_stability_sweep)
  add_executable(${program} ${program}.cc)
  target_link_libraries(${program} PRIVATE seiche_sph seiche_io)
endforeach()
