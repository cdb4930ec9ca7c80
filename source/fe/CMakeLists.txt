# Linear elasticity on deal.II, gmsh meshing (its headers use both), and the CHOLMOD
# (SuiteSparse, through Eigen) sparse Cholesky that the static solver and the reduction share.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

seiche_add_module(fe
  SOURCES
    elasticity_problem.cc
    gmsh_mesh.cc
    material.cc
    mesh_size_field.cc
    sparse_cholesky.cc
    stress_error_indicator.cc
  DEPENDS seiche_io Eigen3::Eigen OpenMP::OpenMP_CXX ${GMSH_LIBRARY} ${CHOLMOD_LIBRARY}
  DEAL_II PUBLIC)
target_include_directories(seiche_fe PUBLIC ${GMSH_INCLUDE_DIR} ${CHOLMOD_INCLUDE_DIR})
