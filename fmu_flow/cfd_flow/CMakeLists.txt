# ff_cfd_flow: the Flow FMU's CFD model (CfdFlow: the solver on a mesh moved with the body and
# deformed by the modes, loads and generalised forces), no FMI and no MPI code; the Flow FMU
# links it.
add_library(ff_cfd_flow STATIC src/cfd_flow.cpp src/load_convergence.cpp)
target_include_directories(ff_cfd_flow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ff_cfd_flow PUBLIC ff_cfd ff_mesh_motion ff_modal_data Eigen3::Eigen)
target_compile_features(ff_cfd_flow PUBLIC cxx_std_20)
ff_target_warnings(ff_cfd_flow)

# ff_cfd_flow_mpi: the same model on the ranks of an MPI job (DistributedCfdFlow), for the
# solver process that a Flow FMU with cfd_ranks > 1 starts (flexflight-cfd --serve).
add_library(ff_cfd_flow_mpi STATIC src/distributed_cfd_flow.cpp)
target_link_libraries(ff_cfd_flow_mpi PUBLIC ff_cfd_flow ff_cfd_mpi MPI::MPI_CXX)
ff_target_warnings(ff_cfd_flow_mpi)
