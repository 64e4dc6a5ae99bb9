// The Flow FMU's CFD model on METIS partitions (DistributedCfdFlow, mpirun with 1, 2, 3 ranks)
// against the same model on the whole mesh in one process (CfdFlow): the Flow FMU's
// cone-cylinder body (half mesh of hexahedra, tests/flow/geo/cone_cylinder_revolved.geo at
// n = 0.75, 5,184 cells; supersonic outflow at the base plane, so no base wake keeps the
// residual up) at Mach 2.9, pitching about its centroid and bending in one mode, second order:
// from the free stream, 21 physical steps with mesh motion (rigid rotation plus IDW
// deformation, GCL geometry).
//
// Start: the free stream at the initial pose (no steady solution: a steady solution's limiter
// is frozen after 4 orders at a state that depends on the iteration path, which leaves the
// steady loads of 1 and 2 ranks 2.9e-6 apart on this case even at 8 orders; the comparison of
// steady solutions is tests/cfd/test_distributed_case's). The first step (BDF1) starts the
// flow impulsively; the 20 after it are BDF2.
//
// Tolerance (the inner-iteration tolerance): the partitions solve the same discrete equations
// (residual bit for bit, tests/cfd/test_distributed_residual) with block-Jacobi LU-SGS, so they
// differ from one process only by what the sub-iterations leave unconverged. Every step
// sub-iterates until the residual fell kInnerDrop = 5 orders (400 sub-iterations at most, which
// no step needs: the count of steps at the limit is printed); the loads of every step then agree
// within kTolerance = 1e-6 relative (|dF| / |F|, |dM| / |M|, |dQ| / |Q|). At 4 orders a step they
// differ by 2.2e-6 (2 ranks): what 4 orders leave is of that size on this body.
#include <gtest/gtest.h>
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <flexflight/cfd_flow/distributed_cfd_flow.hpp>
#include "pitching_body.hpp"

namespace ff::flow {
namespace {

using namespace test;

constexpr double kTolerance = 1e-6;
constexpr double kInnerDrop = 5.0;
constexpr int kSteps = 21;  // BDF1, then 20 BDF2

int rank_of(MPI_Comm c = MPI_COMM_WORLD) {
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}
int size_of(MPI_Comm c = MPI_COMM_WORLD) {
  int s = 1;
  MPI_Comm_size(c, &s);
  return s;
}

// gmsh on rank 0 (a file per rank count: CTest may run them at once), the path on every rank.
std::string make_mesh() {
  std::string path, error;
  if (rank_of() == 0) try {
      path = make_half_cone_cylinder("cone_cylinder_half_np" + std::to_string(size_of()));
    } catch (const std::exception& e) {
      error = e.what();
    }
  int failed = error.empty() ? 0 : 1;
  MPI_Bcast(&failed, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (failed != 0) throw std::runtime_error(rank_of() == 0 ? error : "gmsh failed on rank 0");
  int length = static_cast<int>(path.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  path.resize(static_cast<std::size_t>(length));
  MPI_Bcast(path.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  return path;
}

const std::string& mesh_file() {
  static const std::string path = make_mesh();
  return path;
}

CfdSettings settings(int threads) {
  CfdSettings s = pitching_settings(threads, kInnerDrop);
  s.inner_iterations = 400;
  return s;
}
CfdInputs inputs_at(double t) { return pitching_inputs(t); }

// Sub-iterations of every step, as text, and how many steps used the most allowed.
struct Iterations {
  std::string text;
  int at_limit = 0;
  void add(int used) {
    text += " " + std::to_string(used);
    at_limit += used >= settings(1).inner_iterations ? 1 : 0;
  }
};

// The whole-mesh run: rank 0 alone (two threads) while the others wait without spinning.
std::vector<Record> reference_run(const modal::ModalData& modes) {
  std::vector<Record> out(kSteps, Record(7, 0.0));
  if (rank_of() == 0) {
    const auto start = std::chrono::steady_clock::now();
    CfdFlow flow(mesh_file(), kCentroid, settings(2), &modes, 1);
    flow.steady(inputs_at(0.0));
    Iterations used;
    for (int k = 1; k <= kSteps; ++k) {
      out[static_cast<std::size_t>(k - 1)] = record(flow.step(inputs_at(k * kDt), kDt));
      used.add(flow.loads().inner_iterations);
    }
    std::printf("one process: %d cells, sub-iterations%s (%d steps at the limit); %.1f s\n",
                flow.cells(), used.text.c_str(), used.at_limit,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  MPI_Request barrier;
  MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
  for (int done = 0; done == 0;) {
    MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
    if (done == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (Record& r : out) MPI_Bcast(r.data(), 7, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return out;
}

TEST(DistributedCfdFlow, PitchingBendingBodyMatchesOneProcess) {
  const modal::ModalData modes = bending_mode();
  (void)mesh_file();  // made by gmsh on rank 0 (collective)
  const std::vector<Record> ref = reference_run(modes);
  const auto start = std::chrono::steady_clock::now();
  DistributedCfdFlow flow(MPI_COMM_WORLD, mesh_file(), kCentroid, settings(1), &modes, 1);
  flow.steady(inputs_at(0.0));
  std::vector<Record> got;
  Iterations used;
  for (int k = 1; k <= kSteps; ++k) {
    got.push_back(record(flow.step(inputs_at(k * kDt), kDt)));
    used.add(flow.loads().inner_iterations);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double largest = 0.0;
  for (std::size_t k = 0; k < got.size(); ++k)
    largest = std::max(largest, load_difference(got[k], ref[k]));
  // The loads are the whole body's on every rank.
  double spread = 0.0;
  for (const Record& r : got)
    for (double v : r) {
      double lo = v, hi = v;
      MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
      MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
      spread = std::max(spread, hi - lo);
    }
  if (rank_of() == 0)
    std::printf(
        "%d ranks: the loads of the 21 steps differ from one process's by up to %.3g (relative; "
        "tolerance %.0e); sub-iterations%s (%d steps at the limit); %.1f s\n",
        size_of(), largest, kTolerance, used.text.c_str(), used.at_limit, seconds);
  EXPECT_LE(largest, kTolerance);
  EXPECT_EQ(spread, 0.0);
  // The state per rank: saved, two steps, restored, the same two steps again, bit for bit.
  std::vector<char> bytes;
  flow.save(bytes);
  const Record a1 = record(flow.step(inputs_at((kSteps + 1) * kDt), kDt));
  const Record a2 = record(flow.step(inputs_at((kSteps + 2) * kDt), kDt));
  flow.restore(bytes);
  EXPECT_EQ(record(flow.step(inputs_at((kSteps + 1) * kDt), kDt)), a1);
  EXPECT_EQ(record(flow.step(inputs_at((kSteps + 2) * kDt), kDt)), a2);
  // An inverted cell (a bending far beyond the mesh) stops every rank with the same message,
  // rather than leaving the ranks without one waiting for it.
  CfdInputs wild = inputs_at((kSteps + 3) * kDt);
  wild.q[0] = 0.05;  // 5 cm at the nose of a 1 cm body
  std::string message;
  try {
    flow.step(wild, kDt);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  if (rank_of() == 0) std::printf("inverted: %s\n", message.c_str());
  EXPECT_NE(message.find("mesh motion"), std::string::npos) << message;
}

}  // namespace
}  // namespace ff::flow
