#pragma once
// MPI for the length of a program (RAII), and whether a launcher started it with several ranks.

namespace ff::cfd {

/// The number of ranks the MPI launcher (OpenMPI's mpirun: OMPI_COMM_WORLD_SIZE; PMI_SIZE of
/// other launchers) started this program with; 1 without a launcher. Reads the environment
/// only: a program that runs alone never calls MPI.
[[nodiscard]] int launcher_ranks();

/// MPI_Init_thread (MPI_THREAD_FUNNELED: only the thread that made the session calls MPI; the
/// solver's worker threads never do) and MPI_Finalize. One per program.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  /// MPI_Abort on MPI_COMM_WORLD: ends every rank (an error on some ranks only, which would
  /// leave the others waiting in a collective call).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace ff::cfd
