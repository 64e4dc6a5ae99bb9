#pragma once
// A case on several MPI ranks (mpirun -np N flexflight-cfd case.cfg): every rank reads
// the mesh file and builds the whole mesh, rank 0 partitions it (METIS), every rank keeps its
// partition (subdomain.hpp) and solves it (block Jacobi LU-SGS across partitions); rank 0 writes
// <output>_history.csv, every rank its pieces <output>_<rank>.vtu and <output>_surface_<rank>.vtp,
// rank 0 the index files <output>.pvtu and <output>_surface.pvtp.
//
// Why every rank reads the file rather than rank 0 reading and scattering: each rank then builds
// the whole mesh exactly as one process does (the same RCM order, faces, orientations and
// geometry, bit for bit) and copies its part, so the partition's residual is the whole mesh's to
// the bit, with no mesh serialisation and no rank waiting for rank 0's sends. The price is that
// every rank repeats the face matching and holds the whole mesh while it does (a one-process run
// peaks at about 1 kB a cell): right for meshes of a few million cells with a few ranks per
// node; beyond that rank 0 reading and scattering element lists (or a parallel reader) is the
// next step.
#include <mpi.h>

#include <iosfwd>

#include <flexflight/cfd/case_runner.hpp>

namespace ff::cfd {

/// Runs a case on the ranks of comm: steady, unsteady (time_step > 0: time_steps physical steps
/// on the fixed mesh) or a sweep (sweep_mach / sweep_alpha: every point on the same partitions,
/// rank 0 writes <output>_sweep.csv and <output>_coefficients.csv as run_sweep does; the result
/// is the last point's). log: rank 0's log (other ranks may pass a stream that discards).
/// Forces in the result are the whole body's on every rank. Throws NonPhysicalStateError /
/// DivergedError on every rank together (after writing the _lastgood / _diverged pieces).
CaseResult run_distributed_case(const CaseSetup& setup, MPI_Comm comm, std::ostream& log);

}  // namespace ff::cfd
