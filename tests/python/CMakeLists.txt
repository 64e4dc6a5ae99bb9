# The Python module's tests (unittest, Debian's python3), through CTest.
if(NOT TARGET flexflight_python)
  return()
endif()
set(python_env "PYTHONPATH=${FF_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}")
if(FF_SANITIZE)
  # The interpreter is not instrumented: the sanitizers' run-time libraries go first
  # (LD_PRELOAD), and LeakSanitizer stays off, since it would report the interpreter's own
  # allocations that live until exit.
  foreach(lib asan ubsan)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${lib}.so
                    OUTPUT_VARIABLE ${lib}_path OUTPUT_STRIP_TRAILING_WHITESPACE)
  endforeach()
  list(APPEND python_env "LD_PRELOAD=${asan_path}:${ubsan_path}"
       "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1")
endif()
ff_add_command_test(python_module
  COMMAND ${FF_PYTHON} -m unittest -v test_module
  LABELS integration TIMEOUT 180
  ENVIRONMENT "${python_env}")
set_tests_properties(python_module PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(flexflight_python flexflight)
foreach(t arl_finner_ssp Faulty_fmu Gain_fmu)
  if(TARGET ${t})
    add_dependencies(flexflight_python ${t})
  endif()
endforeach()
