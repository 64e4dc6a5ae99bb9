# Shared helpers for tests that load packed FMUs through the C API.
add_library(ff_fmu_testing STATIC fmu_testing.cpp)
target_include_directories(ff_fmu_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ff_fmu_testing PUBLIC ff_fmu_import GTest::gtest)
ff_target_warnings(ff_fmu_testing)

# Header-only helpers without FMU dependencies (csv_columns.hpp).
add_library(ff_test_support INTERFACE)
target_include_directories(ff_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ff_fmu_testing PUBLIC ff_test_support)
