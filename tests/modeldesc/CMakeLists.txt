ff_add_gtest(test_xml_roundtrip SOURCES test_xml_roundtrip.cpp LIBRARIES ff_modeldesc LABELS unit TIMEOUT 30)
ff_add_gtest(test_variable_table SOURCES test_variable_table.cpp LIBRARIES ff_modeldesc LABELS unit TIMEOUT 30)
ff_add_gtest(test_resource_uri SOURCES test_resource_uri.cpp LIBRARIES ff_modeldesc LABELS unit TIMEOUT 30)
# Checks every packed FMU, so it runs after all of them are built.
ff_add_gtest(test_fmu_schema SOURCES test_fmu_schema.cpp LIBRARIES ff_fmu_testing LABELS fmu TIMEOUT 120)
ff_add_gtest(test_xml_reader_limits SOURCES test_xml_reader_limits.cpp LIBRARIES ff_modeldesc LABELS unit TIMEOUT 60)
