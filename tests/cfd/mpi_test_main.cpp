// main of the CFD tests that run under mpirun: MPI for the program's length, GoogleTest's
// report from rank 0, the failures of every rank named by rank, and a failure on any rank fails
// every rank's exit code.
#include <gtest/gtest.h>
#include <mpi.h>

#include <iostream>

#include <flexflight/cfd/mpi_session.hpp>

namespace {

class RankFailurePrinter final : public ::testing::EmptyTestEventListener {
 public:
  explicit RankFailurePrinter(int rank) : rank_(rank) {}
  void OnTestPartResult(const ::testing::TestPartResult& r) override {
    if (r.failed())
      std::cerr << "rank " << rank_ << ": " << (r.file_name() ? r.file_name() : "?") << ':'
                << r.line_number() << ": " << r.summary() << std::endl;
  }

 private:
  int rank_;
};

}  // namespace

int main(int argc, char** argv) {
  ff::cfd::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (mpi.rank() != 0) {
    ::testing::TestEventListeners& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new RankFailurePrinter(mpi.rank()));
  }
  int result = RUN_ALL_TESTS();
  MPI_Allreduce(MPI_IN_PLACE, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return result;
}
