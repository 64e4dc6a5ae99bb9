include_guard(GLOBAL)
# ff_add_gtest(<name> SOURCES ... [LIBRARIES ...] LABELS <label>... [TIMEOUT s]
#              [ENVIRONMENT VAR=value ...])
# One GoogleTest executable registered as one CTest test.
# Labels: unit, fmu, integration, validation; add "long" to keep a test out
# of the README's test command (long validation runs, benchmarks).
set(FF_TEST_LABELS unit fmu integration validation long)

# Labels checked, timeout (default 120 s), working folder and the test
# environment: where FMUs, schemas, xmllint, gmsh and the sources are.
function(ff_set_test_properties name timeout labels environment)
  foreach(label ${labels})
    if(NOT label IN_LIST FF_TEST_LABELS)
      message(FATAL_ERROR "test ${name}: unknown label '${label}' (${FF_TEST_LABELS})")
    endif()
  endforeach()
  if(NOT timeout)
    set(timeout 120)
  endif()
  if(FF_SANITIZE)  # the sanitized build runs 15-25 times slower
    math(EXPR timeout "${timeout} * 25")
  endif()
  set_tests_properties(${name} PROPERTIES
    LABELS "${labels}"
    TIMEOUT ${timeout}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    ENVIRONMENT "FF_SHARED_DIR=${FF_SHARED_DIR};FF_FMU_DIR=${FF_FMU_OUTPUT_DIR};FF_XMLLINT=${FF_XMLLINT};FF_GMSH=${FF_GMSH};FF_SOURCE_DIR=${PROJECT_SOURCE_DIR};FF_BINARY_DIR=${PROJECT_BINARY_DIR};${environment}")
endfunction()

function(ff_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBRARIES;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT ARG_LABELS)
    message(FATAL_ERROR "ff_add_gtest(${name}): LABELS is required (${FF_TEST_LABELS})")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARG_LIBRARIES})
  ff_target_warnings(${name})
  if(FF_SANITIZE)  # tests that time a run, or read the binaries' dependencies, know it
    target_compile_definitions(${name} PRIVATE FF_SANITIZED_BUILD=1)
  endif()
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  ff_set_test_properties(${name} "${ARG_TIMEOUT}" "${ARG_LABELS}" "${ARG_ENVIRONMENT}")
endfunction()

# ff_add_command_test(<name> COMMAND ... LABELS ... [TIMEOUT s]): a test that
# runs a command (a built tool, a script) and passes on exit code 0.
function(ff_add_command_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "COMMAND;LABELS;ENVIRONMENT" ${ARGN})
  add_test(NAME ${name} COMMAND ${ARG_COMMAND})
  ff_set_test_properties(${name} "${ARG_TIMEOUT}" "${ARG_LABELS}" "${ARG_ENVIRONMENT}")
endfunction()

# ff_add_mpi_gtest(<name> RANKS <n>... SOURCES ... [LIBRARIES ...] LABELS <label>... [TIMEOUT s]
#                  [ENVIRONMENT VAR=value ...])
# One GoogleTest executable whose main starts MPI (SOURCES bring it, e.g.
# tests/cfd/mpi_test_main.cpp), run by mpirun as one CTest test per rank count, <name>_np<n>.
# mpirun gets --oversubscribe (ranks may exceed the cores) and --allow-run-as-root (CI runs as
# root); each test reserves its ranks as CTest processors.
# The sanitizer build: OpenMPI's own allocations that live until exit are no leaks of ours. The
# slow unwinder: OpenMPI's plugins (unloaded at MPI_Finalize, built without frame pointers)
# would end the fast unwinder's stacks before the libmpi frames the suppressions name.
if(FF_SANITIZE)
  set(FF_MPI_TEST_ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan_openmpi.supp:fast_unwind_on_malloc=0")
else()
  set(FF_MPI_TEST_ENVIRONMENT "")
endif()
function(ff_add_mpi_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "RANKS;SOURCES;LIBRARIES;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT ARG_LABELS OR NOT ARG_RANKS)
    message(FATAL_ERROR "ff_add_mpi_gtest(${name}): RANKS and LABELS are required")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest MPI::MPI_CXX ${ARG_LIBRARIES})
  ff_target_warnings(${name})
  foreach(n ${ARG_RANKS})
    add_test(NAME ${name}_np${n}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --oversubscribe
        --allow-run-as-root ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${name}> --gtest_color=no)
    ff_set_test_properties(${name}_np${n} "${ARG_TIMEOUT}" "${ARG_LABELS}"
      "${ARG_ENVIRONMENT};${FF_MPI_TEST_ENVIRONMENT}")
    set_tests_properties(${name}_np${n} PROPERTIES PROCESSORS ${n})
  endforeach()
endfunction()
