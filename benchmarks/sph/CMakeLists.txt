# Run by hand (README.md): ./sph_throughput [csv] [steps]; ./sph_dam_break_convergence [csv]
add_executable(sph_throughput sph_throughput.cc)
target_link_libraries(sph_throughput PRIVATE seiche_sph seiche_io)
