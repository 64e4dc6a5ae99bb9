# The master's tests and their test FMUs.
add_fmu(Mass SOURCES fmus/mass_model.cpp)
add_fmu(Gain SOURCES fmus/gain_model.cpp)
add_fmu(Faulty SOURCES fmus/faulty_model.cpp)

# A shared library exporting only two fmi2 functions (the missing-symbol case).
add_library(broken_fmu_library SHARED fmus/broken_library.c)
set_target_properties(broken_fmu_library PROPERTIES PREFIX "" OUTPUT_NAME broken_fmu_library)
ff_target_warnings(broken_fmu_library)

add_library(ff_master_testing STATIC master_test_support.cpp)
target_include_directories(ff_master_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ff_master_testing PUBLIC ff_fmu_testing ff_master PRIVATE PkgConfig::LIBZIP)
target_compile_definitions(ff_master_testing PUBLIC
  FF_TEST_SYSTEMS="${CMAKE_CURRENT_SOURCE_DIR}/systems"
  FF_BROKEN_LIBRARY="$<TARGET_FILE:broken_fmu_library>")
ff_target_warnings(ff_master_testing)

ff_add_gtest(test_master_ssp SOURCES test_ssp.cpp
  LIBRARIES ff_master_testing LABELS unit TIMEOUT 60)

ff_add_gtest(test_master_system SOURCES test_system.cpp
  LIBRARIES ff_master_testing LABELS fmu TIMEOUT 60)
add_dependencies(test_master_system Mass_fmu Gain_fmu flexflight)

ff_add_gtest(test_master_coupling SOURCES test_coupling.cpp
  LIBRARIES ff_master_testing LABELS fmu integration TIMEOUT 60)
add_dependencies(test_master_coupling Mass_fmu Gain_fmu)

ff_add_gtest(test_master_errors SOURCES test_errors.cpp
  LIBRARIES ff_master_testing LABELS integration TIMEOUT 120)
add_dependencies(test_master_errors Mass_fmu Gain_fmu broken_fmu_library flexflight)

ff_add_gtest(test_master_faults SOURCES test_faults.cpp
  LIBRARIES ff_master_testing LABELS integration TIMEOUT 60)
add_dependencies(test_master_faults Faulty_fmu Gain_fmu Mass_fmu flexflight)

# Issue 9: strong coupling, step control, trim.
add_fmu(Structure SOURCES fmus/structure_model.cpp)
add_fmu(AddedMass SOURCES fmus/added_mass_model.cpp)
add_fmu(Lag SOURCES fmus/lag_model.cpp)
add_fmu(TrimAero SOURCES fmus/trim_aero_model.cpp)

ff_add_gtest(test_master_strong_coupling SOURCES test_strong_coupling.cpp
  LIBRARIES ff_master_testing LABELS integration TIMEOUT 60)
add_dependencies(test_master_strong_coupling Structure_fmu AddedMass_fmu flexflight)

ff_add_gtest(test_master_step_control SOURCES test_step_control.cpp
  LIBRARIES ff_master_testing LABELS integration TIMEOUT 60)
add_dependencies(test_master_step_control Lag_fmu)

ff_add_gtest(test_master_trim SOURCES test_trim.cpp
  LIBRARIES ff_master_testing LABELS integration TIMEOUT 120)
add_dependencies(test_master_trim TrimAero_fmu RigidBody_fmu flexflight)
target_compile_definitions(test_master_trim PRIVATE
  FF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FF_FLEXIBLE_MISSILE="${PROJECT_BINARY_DIR}/examples/flexible_missile/flexible")
if(TARGET flexible_missile_flexible_ssp)
  add_dependencies(test_master_trim flexible_missile_flexible_ssp)
endif()

# Issue 18: fmi2Discard and fmi2Terminated (FMI 2.0 CS) with a hand-written FMU,
# packed by the test (fmus/step_limits/: library + modelDescription.xml).
add_library(StepLimits SHARED fmus/step_limits/step_limits.cpp)
set_target_properties(StepLimits PROPERTIES PREFIX "" OUTPUT_NAME StepLimits)
target_include_directories(StepLimits PRIVATE ${PROJECT_SOURCE_DIR}/modeldesc/include)
target_compile_definitions(StepLimits PRIVATE FF_FMI2_EXPORTING)
ff_target_warnings(StepLimits)
ff_add_gtest(test_master_discard SOURCES test_discard.cpp
  LIBRARIES ff_master_testing LABELS integration TIMEOUT 60)
add_dependencies(test_master_discard StepLimits flexflight)
target_compile_definitions(test_master_discard PRIVATE
  FF_STEP_LIMITS_LIBRARY="$<TARGET_FILE:StepLimits>"
  FF_STEP_LIMITS_XML="${CMAKE_CURRENT_SOURCE_DIR}/fmus/step_limits/modelDescription.xml")
