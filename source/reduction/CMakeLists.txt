# Craig–Bampton reduction (doc/design.md): depends on fe; eigenproblems by ARPACK through deal.II
# with CHOLMOD (fe's sparse Cholesky, SuiteSparse through Eigen) as the shift-invert
# factorisation. Its headers do not include deal.II, but they include fe's, which do.
seiche_add_module(reduction
  SOURCES
    craig_bampton_basis.cc
    input_hash.cc
    reduced_model.cc
    shift_invert_eigensolver.cc
    superelement_cache.cc
  DEPENDS seiche_fe seiche_io Eigen3::Eigen
  DEAL_II PUBLIC)
