#pragma once
// The Flow FMU's CFD model (cfd_flow.hpp) on the ranks of an MPI communicator: the solver
// process that a Flow FMU with cfd_ranks = N > 1 starts (mpirun -np N flexflight-cfd --serve)
// holds one of these on every rank. Every rank reads the mesh, rank 0 partitions it (METIS),
// every rank keeps one partition with its halo (cfd/subdomain.hpp) and a CfdFlow on it: the
// mesh moves and deforms on every partition (each rank deforms its own nodes from the whole
// wall's motion), LU-SGS runs block Jacobi across the partitions, and loads and Q_i are summed.
//
// Every call is collective: every rank makes it with the same arguments (the server broadcasts
// them), and the loads come back the same on every rank. An error on any rank is thrown on every
// rank as a std::runtime_error carrying the message of the lowest-numbered rank that failed, so
// that no rank is left waiting in a collective call. The FMU state is kept per rank: save()
// gives this rank's part, restore() takes the part saved by the same rank of a job with the same
// ranks, mesh and settings.
#include <mpi.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <flexflight/cfd_flow/cfd_flow.hpp>

namespace ff::flow {

class DistributedCfdFlow {
 public:
  /// Collective over comm (duplicated: the object has its own message space). Every rank reads
  /// mesh_file; modal (may be null when n_modes = 0) must be the same data on every rank.
  DistributedCfdFlow(MPI_Comm comm, const std::filesystem::path& mesh_file, double x_cg,
                     const CfdSettings& settings, const modal::ModalData* modal, int n_modes);
  ~DistributedCfdFlow();
  DistributedCfdFlow(const DistributedCfdFlow&) = delete;
  DistributedCfdFlow& operator=(const DistributedCfdFlow&) = delete;

  /// As CfdFlow::steady and CfdFlow::step; collective.
  const CfdLoads& steady(const CfdInputs& in);
  const CfdLoads& step(const CfdInputs& end, double dt);
  [[nodiscard]] const CfdLoads& loads() const;
  /// As CfdFlow's (the same on every rank; the cost by this rank's clocks).
  [[nodiscard]] const CfdInnerStatistics& inner_statistics() const;
  [[nodiscard]] const CfdStepCost& cost() const;

  /// Cells of the whole mesh.
  [[nodiscard]] long long cells() const;
  /// Collective: every rank writes its pieces <prefix>_<rank>.vtu and <prefix>_surface_<rank>.vtp,
  /// rank 0 also the index files <prefix>.pvtu and <prefix>_surface.pvtp.
  void write_vtk(const std::string& prefix, double p_inf, double q_inf) const;

  /// This rank's part of the state, and back (collective: errors are thrown on every rank).
  void save(std::vector<char>& bytes) const;
  void restore(const std::vector<char>& bytes);

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

 private:
  struct Impl;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ff::flow
