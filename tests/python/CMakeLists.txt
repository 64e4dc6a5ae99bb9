# The Python module's tests (unittest, Debian's python3), through CTest.
if(NOT TARGET flexflight_python)
  return()
endif()
ff_add_command_test(python_module
  COMMAND ${FF_PYTHON} -m unittest -v test_module
  LABELS integration TIMEOUT 180
  ENVIRONMENT "PYTHONPATH=${FF_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python_module PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(flexflight_python flexflight)
foreach(t arl_finner_ssp Faulty_fmu Gain_fmu)
  if(TARGET ${t})
    add_dependencies(flexflight_python ${t})
  endif()
endforeach()
