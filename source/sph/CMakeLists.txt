# Weakly compressible SPH: stands alone (Eigen and OpenMP only, no deal.II, no mbd). NATIVE: the
# particle loops vectorise, and its headers hold only Vector2d/3d, Matrix3d, AlignedBox and
# VectorXd, whose layout and allocation the project-wide 16-byte Eigen alignment makes the same
# with and without -march=native.
seiche_add_module(sph
  SOURCES
    cell_linked_list.cc
    openmp_environment.cc
    dynamic_boundary_wall.cc
    fluid_parameters.cc
    oscillation_fit.cc
    prescribed_sway.cc
    probes.cc
    tank_fluid.cc
    tank_particles.cc
    thread_count_tuner.cc
    weakly_compressible_sph.cc
  DEPENDS Eigen3::Eigen OpenMP::OpenMP_CXX
  NATIVE)
