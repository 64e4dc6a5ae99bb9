# Flow tests: atmosphere, coefficient and strip models against independent
# references; the 6-DOF with the coefficient model against linear theory; the
# packed Flow FMU through the C API; the ARL case with both FMUs.
ff_add_gtest(flow_unit
  SOURCES test_atmosphere.cpp test_coefficient_model.cpp test_strip_model.cpp
  LIBRARIES ff_aero
  LABELS unit TIMEOUT 60)
target_include_directories(flow_unit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

ff_add_gtest(flow_linear_theory
  SOURCES test_linear_theory.cpp
  LIBRARIES ff_aero ff_rigidbody
  LABELS validation TIMEOUT 60)
target_include_directories(flow_linear_theory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(EXISTS ${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt AND TARGET Flow_fmu)
  ff_add_gtest(flow_fmu
    SOURCES test_flow_fmu.cpp
    LIBRARIES ff_fmu_testing ff_aero
    LABELS fmu TIMEOUT 60)
  add_dependencies(flow_fmu Flow_fmu)
endif()

if(TARGET arl_finner_ssp AND TARGET flexflight AND EXISTS ${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt)
  ff_add_gtest(flow_arl_case
    SOURCES test_arl_case.cpp
    LIBRARIES ff_fmu_testing ff_aero
    LABELS integration TIMEOUT 60
    ENVIRONMENT "FF_FLEXFLIGHT=$<TARGET_FILE:flexflight>"
                "FF_ARL_SSP=$<TARGET_PROPERTY:arl_finner_ssp,FF_SSP_FILE>")
  add_dependencies(flow_arl_case arl_finner_ssp flexflight Flow_fmu)
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt AND TARGET Flow_fmu)
  ff_add_gtest(flow_fmu_modal
    SOURCES test_flow_fmu_modal.cpp
    LIBRARIES ff_fmu_testing ff_aero
    LABELS fmu TIMEOUT 60)
  target_include_directories(flow_fmu_modal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(flow_fmu_modal Flow_fmu)
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt AND TARGET Flow_fmu)
  ff_add_gtest(flow_cfd
    SOURCES test_flow_cfd.cpp
    LIBRARIES ff_fmu_testing ff_aero ff_cfd
    LABELS validation TIMEOUT 120)
  add_dependencies(flow_cfd Flow_fmu)
endif()

# Pitch damping with model = cfd on a half cone-cylinder mesh of hexahedra made by gmsh at test
# time (tests/flow/geo/cone_cylinder_revolved.geo), second order. flow_cfd_pitch: n = 1 (12 288
# cells); flow_cfd_pitch_fine (long): n = 2 (98 304 cells). Taylor-Maccoll from tests/cfd.
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt AND TARGET Flow_fmu)
  ff_add_gtest(flow_cfd_pitch
    SOURCES test_flow_cfd_pitch.cpp
    LIBRARIES ff_fmu_testing ff_aero ff_cfd
    LABELS validation TIMEOUT 300
    ENVIRONMENT "FF_PITCH_N=1")
  target_include_directories(flow_cfd_pitch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/tests/cfd)
  add_dependencies(flow_cfd_pitch Flow_fmu)
  add_test(NAME flow_cfd_pitch_fine COMMAND flow_cfd_pitch --gtest_color=no)
  ff_set_test_properties(flow_cfd_pitch_fine 3600 "validation;long" "FF_PITCH_N=2;FF_PITCH_PLUNGE=1")
endif()

# model = cfd with cfd_ranks = 2: the CFD as a separate MPI job started by the FMU (FMU state
# through the job, a killed job, a hung job, bad cfd_server / cfd_mpirun). The FMU finds the
# build tree's flexflight-cfd itself (cfd_server empty).
if(EXISTS ${PROJECT_SOURCE_DIR}/tests/support/CMakeLists.txt AND TARGET Flow_fmu
   AND TARGET flexflight-cfd)
  ff_add_gtest(flow_cfd_job
    SOURCES test_flow_cfd_job.cpp
    LIBRARIES ff_fmu_testing
    LABELS fmu TIMEOUT 120)
  add_dependencies(flow_cfd_job Flow_fmu flexflight-cfd)
  set_tests_properties(flow_cfd_job PROPERTIES PROCESSORS 2)
endif()

# The CFD job's wire (ff_cfd_job) alone: messages, end of file, short frames, timeouts.
ff_add_gtest(cfd_job_channel
  SOURCES test_cfd_job_channel.cpp
  LIBRARIES ff_cfd_job
  LABELS unit TIMEOUT 60)
