# The Python module `flexflight` (pybind11) over the master library, built
# into this folder of the build tree: PYTHONPATH=build/master/python.
# Debian's own interpreter (/usr/bin/python3, which has numpy and pybind11),
# even when another python3 comes first on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_FOUND)
  ff_missing("Python 3 headers" python3-dev)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  ff_missing("pybind11" "pybind11-dev python3-pybind11")
endif()
set(FF_PYTHON "${Python_EXECUTABLE}" CACHE INTERNAL "Python of the module, its tests and scripts")
set(FF_PYTHON_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL "Where the module is built")

add_library(ff_scripted STATIC src/array_recorder.cpp src/scripted_system.cpp)
target_include_directories(ff_scripted PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ff_scripted PUBLIC ff_master ff_trim)
ff_target_warnings(ff_scripted)

pybind11_add_module(flexflight_python src/module.cpp)
set_target_properties(flexflight_python PROPERTIES OUTPUT_NAME flexflight
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(flexflight_python PRIVATE ff_scripted)
ff_target_warnings(flexflight_python)
