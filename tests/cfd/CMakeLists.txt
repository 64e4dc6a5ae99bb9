# CFD solver tests: unit tests and validation against analytic references (meshes by gmsh).
ff_add_gtest(cfd_wedge SOURCES test_wedge.cpp LIBRARIES ff_cfd LABELS validation TIMEOUT 120)
ff_add_gtest(cfd_cone SOURCES test_cone.cpp LIBRARIES ff_cfd LABELS validation TIMEOUT 120)
ff_add_gtest(cfd_order SOURCES test_order.cpp LIBRARIES ff_cfd LABELS validation TIMEOUT 120)
ff_add_gtest(cfd_mesh SOURCES test_mesh.cpp LIBRARIES ff_cfd LABELS unit TIMEOUT 60)
ff_add_gtest(cfd_numerics SOURCES test_numerics.cpp LIBRARIES ff_cfd LABELS unit TIMEOUT 60)
ff_add_gtest(cfd_solver SOURCES test_solver.cpp LIBRARIES ff_cfd LABELS unit TIMEOUT 60)
ff_add_gtest(cfd_newton_krylov SOURCES test_newton_krylov.cpp LIBRARIES ff_cfd LABELS validation
  TIMEOUT 120)
ff_add_gtest(cfd_thread_pool SOURCES test_thread_pool.cpp LIBRARIES ff_cfd LABELS unit TIMEOUT 60)
ff_add_gtest(cfd_command SOURCES test_command.cpp LIBRARIES ff_cfd LABELS unit TIMEOUT 60
  ENVIRONMENT FF_CFD_EXE=$<TARGET_FILE:flexflight-cfd>)
add_dependencies(cfd_command flexflight-cfd)
ff_add_gtest(cfd_bdf2 SOURCES test_bdf2.cpp LIBRARIES ff_cfd LABELS validation TIMEOUT 300)
ff_add_gtest(cfd_sweep_table SOURCES test_sweep_table.cpp LIBRARIES ff_cfd ff_aero LABELS unit
  TIMEOUT 120 ENVIRONMENT FF_CFD_EXE=$<TARGET_FILE:flexflight-cfd>)
add_dependencies(cfd_sweep_table flexflight-cfd)
ff_add_gtest(cfd_ale_gcl SOURCES test_ale_gcl.cpp LIBRARIES ff_cfd ff_mesh_motion LABELS validation
  TIMEOUT 60)
ff_add_gtest(cfd_ale_translation SOURCES test_ale_translation.cpp LIBRARIES ff_cfd
  LABELS validation TIMEOUT 60)
ff_add_gtest(cfd_surface_loads SOURCES test_surface_loads.cpp LIBRARIES ff_cfd LABELS validation
  TIMEOUT 60)
ff_add_gtest(cfd_conical_flow SOURCES test_conical_flow.cpp LABELS unit TIMEOUT 60)
# scripts/grid_convergence.py against Celik et al. (2008) and exact data: Debian's python3, which
# has numpy (the test exits 77, skipped, where numpy is missing).
if(FF_PYTHON)
  set(ff_gci_python "${FF_PYTHON}")
else()
  find_program(ff_gci_python python3 HINTS /usr/bin)
endif()
if(ff_gci_python)
  ff_add_command_test(cfd_grid_convergence
    COMMAND ${ff_gci_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_grid_convergence.py
    LABELS unit TIMEOUT 60)
  set_tests_properties(cfd_grid_convergence PROPERTIES SKIP_RETURN_CODE 77)
  # scripts/cfd_components.py (loads by part) against sums by hand on a synthetic surface.
  ff_add_command_test(cfd_components
    COMMAND ${ff_gci_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_cfd_components.py
    LABELS unit TIMEOUT 60)
  set_tests_properties(cfd_components PROPERTIES SKIP_RETURN_CODE 77)
  # scripts/cfd_table.py (the coefficient-model table from a sweep) on a sweep written by the test.
  ff_add_command_test(cfd_table_script
    COMMAND ${ff_gci_python} -m unittest -v test_cfd_table
    LABELS unit TIMEOUT 60)
  set_tests_properties(cfd_table_script PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()
# The 10 degree cone at Mach 3, alpha = 2 deg, against Stone's first-order theory (issue 14):
# mesh pairs of the tetrahedral geo/cone3d.geo and the structured geo/cone3d_structured.geo in
# CI (about 70 s on 2 loaded cores); the study (structured levels 0-4; the tetrahedral families
# with FF_CONE_TET_FAMILIES=1) as a long test.
ff_add_gtest(cfd_cone_incidence SOURCES test_cone_incidence.cpp LIBRARIES ff_cfd
  LABELS validation TIMEOUT 300)
ff_add_gtest(cfd_cone_incidence_study SOURCES test_cone_incidence_study.cpp LIBRARIES ff_cfd
  LABELS validation long TIMEOUT 7200 ENVIRONMENT FF_GCI_PYTHON=${ff_gci_python})
# Domain decomposition (issue 16): METIS partitions and subdomains in one process; the halo
# exchange and the distributed residual under mpirun (ranks given; mpirun --oversubscribe).
ff_add_gtest(cfd_cell_partition SOURCES test_cell_partition.cpp LIBRARIES ff_cfd_mpi LABELS unit
  TIMEOUT 60)
ff_add_mpi_gtest(cfd_halo_exchange RANKS 2 3 4 SOURCES test_halo_exchange.cpp mpi_test_main.cpp
  LIBRARIES ff_cfd_mpi LABELS unit TIMEOUT 60)
ff_add_mpi_gtest(cfd_distributed_residual RANKS 1 2 3
  SOURCES test_distributed_residual.cpp mpi_test_main.cpp LIBRARIES ff_cfd_mpi LABELS unit
  TIMEOUT 120)
ff_add_gtest(cfd_distributed_case SOURCES test_distributed_case.cpp LABELS integration
  TIMEOUT 300 ENVIRONMENT FF_CFD_EXE=$<TARGET_FILE:flexflight-cfd> FF_MPIEXEC=${MPIEXEC_EXECUTABLE}
  ${FF_MPI_TEST_ENVIRONMENT})
add_dependencies(cfd_distributed_case flexflight-cfd)
set_tests_properties(cfd_distributed_case PROPERTIES PROCESSORS 2)
# Laminar Navier–Stokes (issue 15): the flat plate against Blasius.
ff_add_gtest(cfd_laminar_flat_plate SOURCES test_laminar_flat_plate.cpp LIBRARIES ff_cfd
  LABELS validation TIMEOUT 300)
# RANS with Spalart–Allmaras (issue 15): the TMR's turbulent flat plate.
ff_add_gtest(cfd_spalart_allmaras SOURCES test_spalart_allmaras.cpp LIBRARIES ff_cfd LABELS unit)
ff_add_gtest(cfd_sa_mms SOURCES test_sa_mms.cpp LIBRARIES ff_cfd LABELS validation TIMEOUT 300)
ff_add_gtest(cfd_turbulent_flat_plate SOURCES test_turbulent_flat_plate.cpp LIBRARIES ff_cfd
  LABELS validation TIMEOUT 300)
ff_add_command_test(cfd_turbulent_flat_plate_study
  COMMAND $<TARGET_FILE:cfd_turbulent_flat_plate> --gtest_color=no --gtest_filter=*GridConvergence*
  LABELS validation long TIMEOUT 3600 ENVIRONMENT FF_TMR_PLATE_STUDY=1)
ff_add_gtest(cfd_viscous_mms SOURCES test_viscous_mms.cpp LIBRARIES ff_cfd LABELS validation
  TIMEOUT 300)
ff_add_command_test(cfd_viscous_mms_finer
  COMMAND $<TARGET_FILE:cfd_viscous_mms> --gtest_color=no --gtest_filter=*Finer
  LABELS validation long TIMEOUT 900 ENVIRONMENT FF_MMS_FINER=1)
ff_add_gtest(cfd_wall_distance SOURCES test_wall_distance.cpp LIBRARIES ff_cfd LABELS unit
  TIMEOUT 60)
