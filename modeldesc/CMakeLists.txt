# Model description data, writer, reader and checks (used by FMUs and master).
add_library(ff_modeldesc STATIC
  src/model_description.cpp
  src/variable_table.cpp
  src/description_check.cpp
  src/xml_writer.cpp
  src/xml_reader.cpp
  src/resource_uri.cpp
  src/si_units.cpp
  src/file_limits.cpp)
target_include_directories(ff_modeldesc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ff_modeldesc PRIVATE ${FF_PUGIXML})
set_target_properties(ff_modeldesc PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ff_target_warnings(ff_modeldesc)

# The Model base class and description builder, for every model.
add_library(ff_fmi2_model STATIC export/model.cpp)
target_link_libraries(ff_fmi2_model PUBLIC ff_modeldesc)
set_target_properties(ff_fmi2_model PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ff_target_warnings(ff_fmi2_model)

# The fmi2 C functions; an object library so every function lands in the FMU.
# CRC-32 of the FMU states: zlib (zlib1g-dev, via libzip-dev), linked statically so
# that an FMU needs nothing but libc (test_fmu_schema checks).
find_library(FF_ZLIB_STATIC NAMES libz.a REQUIRED)
add_library(ff_fmi2_export OBJECT export/instance.cpp export/state_frame.cpp
  export/fmi2_functions.cpp)
target_link_libraries(ff_fmi2_export PUBLIC ff_fmi2_model ${FF_ZLIB_STATIC})
set_target_properties(ff_fmi2_export PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
ff_target_warnings(ff_fmi2_export)

# main() of the build-time modelDescription.xml generator.
add_library(ff_mdgen_main OBJECT export/mdgen_main.cpp)
target_link_libraries(ff_mdgen_main PUBLIC ff_fmi2_model)
ff_target_warnings(ff_mdgen_main)
