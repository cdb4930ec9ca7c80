// GoogleTest main for tests that use Trilinos (the FE matrices and vectors, ML), which needs
// MPI: it is initialised before the first test and finalised after the last. One process; the
// thread count follows OMP_NUM_THREADS and the machine (WorkStream).
#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
