# Run by hand (README.md):
#   ./sph_throughput [csv] [steps] [max threads]   particle-steps/s, 1..max threads
#   ./sph_dam_break_convergence [csv]             front error and run time against dx
#   ./sph_stability_sweep [csv] [sway periods]    CFL, c0, alpha sweeps; long resonant sway
#   ./sph_free_sloshing_period [csv] [t] [dx:a0]  free mode-1 period against dx and amplitude
#   ./sloshing_convergence.py seiche out dx...    resonant sway P1 / force against dx, run time
foreach(program sph_throughput sph_dam_break_convergence sph_stability_sweep
    sph_free_sloshing_period)
  add_executable(${program} ${program}.cc)
  target_link_libraries(${program} PRIVATE seiche_sph seiche_io)
endforeach()
