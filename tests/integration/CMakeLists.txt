# Coupled free flights with the CFD inside the Flow FMU (issue 8), through the `flexflight`
# command (FMUs loaded through the FMI C API): a short one on the default coarse mesh in CI,
# and the ARL finner's long validation (label long, examples/arl_finner/run_cfd_validation.sh).
if(NOT TARGET arl_finner_ssp OR NOT TARGET flexflight OR NOT TARGET flexflight-cfd
   OR NOT EXISTS ${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt)
  return()
endif()

ff_add_gtest(integration_cfd_free_flight
  SOURCES test_cfd_free_flight.cpp
  LIBRARIES ff_fmu_testing ff_aero
  LABELS integration TIMEOUT 120
  ENVIRONMENT "FF_FLEXFLIGHT=$<TARGET_FILE:flexflight>"
              "FF_FLEXFLIGHT_CFD=$<TARGET_FILE:flexflight-cfd>"
              "FF_ARL_SSP=$<TARGET_PROPERTY:arl_finner_ssp,FF_SSP_FILE>")
add_dependencies(integration_cfd_free_flight arl_finner_ssp flexflight flexflight-cfd Flow_fmu
                 RigidBody_fmu)

# The Flow FMU's CFD as an MPI job (cfd_ranks = 2) against the in-process solver over 5 coupled
# steps of the ARL system.
ff_add_gtest(integration_cfd_job_ranks
  SOURCES test_cfd_job_ranks.cpp
  LIBRARIES ff_test_support
  LABELS integration TIMEOUT 120
  ENVIRONMENT "FF_FLEXFLIGHT=$<TARGET_FILE:flexflight>"
              "FF_ARL_SSP=$<TARGET_PROPERTY:arl_finner_ssp,FF_SSP_FILE>")
add_dependencies(integration_cfd_job_ranks arl_finner_ssp flexflight flexflight-cfd Flow_fmu
                 RigidBody_fmu)
set_tests_properties(integration_cfd_job_ranks PROPERTIES PROCESSORS 2)

# The ARL finner's CFD flight against the coefficient model fed by the CFD's steady sweep
# (about 15 min on 2 cores): `ctest -L long -R arl_cfd`.
ff_add_command_test(integration_arl_cfd_validation
  COMMAND bash ${PROJECT_SOURCE_DIR}/examples/arl_finner/run_cfd_validation.sh
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/arl_cfd_validation
  LABELS long TIMEOUT 3600)
