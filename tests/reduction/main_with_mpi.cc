// GoogleTest main for the reduction tests: Trilinos (the FE matrices and ML) needs MPI, so it is
// initialised before the first test and finalised after the last. One process.
#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
