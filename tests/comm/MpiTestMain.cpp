// GoogleTest entry point for the comm unit tests: they use MPI (HDF5 through MPI-IO on
// MPI_COMM_SELF), so MPI is initialised around the tests.
#include <gtest/gtest.h>
#include <mpi.h>

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  ::testing::InitGoogleTest(&argc, argv);
  const int result = RUN_ALL_TESTS();
  MPI_Finalize();
  return result;
}
