# The export-layer test FMU (damped oscillator) and the export layer's tests.
add_fmu(Oscillator
  SOURCES oscillator/oscillator_model.cpp
  RESOURCES oscillator/resources)

ff_add_gtest(test_oscillator_fmu SOURCES test_oscillator_fmu.cpp
  LIBRARIES ff_fmu_testing LABELS fmu TIMEOUT 60)
add_dependencies(test_oscillator_fmu Oscillator_fmu)

ff_add_gtest(test_state_machine SOURCES test_state_machine.cpp
  LIBRARIES ff_fmu_testing LABELS fmu TIMEOUT 60)
add_dependencies(test_state_machine Oscillator_fmu)

# A test FMU whose doStep throws a non-std exception on demand (fmi2Fatal).
add_fmu(Fatal SOURCES fatal/fatal_model.cpp)

find_package(ZLIB REQUIRED)
# FMU state integrity (checksum, forged fields, all-or-nothing restore), NaN
# communication points, sticky Fatal, SetReal bounds; forges states with the
# layer's own framing code.
ff_add_gtest(test_fmu_state_integrity
  SOURCES test_fmu_state_integrity.cpp ${PROJECT_SOURCE_DIR}/modeldesc/export/state_frame.cpp
  LIBRARIES ff_fmu_testing ff_modeldesc ZLIB::ZLIB LABELS fmu TIMEOUT 60)
target_include_directories(test_fmu_state_integrity PRIVATE ${PROJECT_SOURCE_DIR}/modeldesc/export)
add_dependencies(test_fmu_state_integrity Oscillator_fmu Fatal_fmu Flow_fmu RigidBody_fmu Modal_fmu)

ff_add_gtest(test_bounded_work SOURCES test_bounded_work.cpp
  LIBRARIES ff_fmu_testing LABELS fmu TIMEOUT 60)
add_dependencies(test_bounded_work Flow_fmu RigidBody_fmu Modal_fmu)
