# The Flow FMU's CFD model (fmu_flow/cfd_flow).
ff_add_gtest(cfd_flow_load_convergence SOURCES test_load_convergence.cpp LIBRARIES ff_cfd_flow
  LABELS unit TIMEOUT 60)
# The sub-iterations' load tolerance and the cost breakdown on the pitching half cone-cylinder.
ff_add_gtest(cfd_flow_inner_convergence SOURCES test_inner_convergence.cpp LIBRARIES ff_cfd_flow
  LABELS integration TIMEOUT 300)
set_tests_properties(cfd_flow_inner_convergence PROPERTIES PROCESSORS 2)
# CfdFlow on METIS partitions under mpirun against CfdFlow on the whole mesh in one process
# (moving and deforming mesh, BDF2 dual time).
if(TARGET ff_cfd_flow_mpi)
  ff_add_mpi_gtest(cfd_flow_distributed RANKS 1 2 3
    SOURCES test_distributed_cfd_flow.cpp ${PROJECT_SOURCE_DIR}/tests/cfd/mpi_test_main.cpp
    LIBRARIES ff_cfd_flow_mpi LABELS integration TIMEOUT 300)
endif()
