#pragma once
// flexflight-cfd --serve <socket>: the CFD job of a Flow FMU with cfd_ranks > 1 (always under
// mpirun, also with one rank). Rank 0 connects to the FMU's socket and reads its requests
// (fmu_flow/cfd_job/include/flexflight/cfd_job/messages.hpp), broadcasts each so that every rank
// makes the same DistributedCfdFlow call, and replies. Errors of a request come back as error
// replies and the job goes on; an error that may be one rank's alone ends the job (MPI_Abort)
// after rank 0 tried to send its message. The job ends on quit or when the FMU closes the
// connection.
#include <string>

namespace ff::cfd_serve {

/// Runs the job until quit or end of the connection; returns the exit code.
int run_serve(int& argc, char**& argv, const std::string& socket_path, int threads);

}  // namespace ff::cfd_serve
