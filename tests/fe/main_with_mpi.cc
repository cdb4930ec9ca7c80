// GoogleTest main for the FE tests. Trilinos (Epetra maps of the matrices and vectors, ML)
// needs MPI, so MPI is initialised before any test runs and finalised after the last one.
// One MPI process; the thread count follows OMP_NUM_THREADS / the machine (WorkStream).
#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
