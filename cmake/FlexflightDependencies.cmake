# Finds every dependency; a missing one stops the configure step with the
# name of the Debian package that provides it.
include_guard(GLOBAL)
find_package(PkgConfig QUIET)

function(ff_missing what debian_package)
  message(FATAL_ERROR
    "flexflight: ${what} not found. On Debian 12 install it with:\n"
    "    apt-get install ${debian_package}\n"
    "(scripts/setup.sh installs every dependency.)")
endfunction()

find_package(Eigen3 3.4 CONFIG QUIET)
if(NOT TARGET Eigen3::Eigen)
  ff_missing("Eigen 3.4" libeigen3-dev)
endif()

find_package(SUNDIALS 6.4 CONFIG QUIET)
if(NOT TARGET SUNDIALS::cvode_shared OR NOT TARGET SUNDIALS::kinsol_shared
   OR NOT TARGET SUNDIALS::nvecserial_shared)
  ff_missing("SUNDIALS 6.4 (CVODE, KINSOL)" libsundials-dev)
endif()

find_package(pugixml CONFIG QUIET)
if(NOT TARGET pugixml::pugixml)
  if(TARGET pugixml)
    add_library(pugixml::pugixml ALIAS pugixml)
  else()
    ff_missing("pugixml" libpugixml-dev)
  endif()
endif()

# FMUs carry their libraries inside: the static archives (position
# independent on Debian) where they exist, so an FMU's .so needs only libc
# and libm on the machine that imports it.
if(TARGET pugixml::static)
  set(FF_PUGIXML pugixml::static)
else()
  set(FF_PUGIXML pugixml::pugixml)
endif()
add_library(ff_sundials_cvode INTERFACE)
if(TARGET SUNDIALS::cvode_static AND TARGET SUNDIALS::nvecserial_static)
  target_link_libraries(ff_sundials_cvode INTERFACE SUNDIALS::cvode_static SUNDIALS::nvecserial_static)
else()
  target_link_libraries(ff_sundials_cvode INTERFACE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared)
endif()
# The CFD's Newton–Krylov step: SPGMR on serial vectors.
add_library(ff_sundials_krylov INTERFACE)
if(TARGET SUNDIALS::sunlinsolspgmr_static AND TARGET SUNDIALS::nvecserial_static)
  target_link_libraries(ff_sundials_krylov INTERFACE SUNDIALS::sunlinsolspgmr_static
                                                     SUNDIALS::nvecserial_static)
else()
  target_link_libraries(ff_sundials_krylov INTERFACE SUNDIALS::sunlinsolspgmr_shared
                                                     SUNDIALS::nvecserial_shared)
endif()

find_package(CLI11 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  ff_missing("CLI11" libcli11-dev)
endif()

if(NOT PKG_CONFIG_FOUND)
  ff_missing("pkg-config" pkg-config)
endif()
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt>=3.11)
if(NOT IPOPT_FOUND)
  ff_missing("Ipopt 3.11" coinor-libipopt-dev)
endif()

# libzip through pkg-config: Debian's CMake package file for libzip refers
# to the zipcmp/zipmerge tools of another package and fails without them.
pkg_check_modules(LIBZIP QUIET IMPORTED_TARGET libzip)
if(NOT LIBZIP_FOUND)
  ff_missing("libzip" libzip-dev)
endif()

find_package(Threads REQUIRED)

# The CFD solver's domain decomposition (fmu_flow/cfd, library ff_cfd_mpi): MPI for the ranks,
# METIS for the partitions. ff_cfd itself and the FMUs do not link either.
find_package(MPI COMPONENTS CXX QUIET)
if(NOT MPI_CXX_FOUND OR NOT MPIEXEC_EXECUTABLE)
  ff_missing("MPI (OpenMPI: mpi.h, libmpi, mpirun)" "libopenmpi-dev openmpi-bin")
endif()
find_path(FF_METIS_INCLUDE_DIR metis.h)
find_library(FF_METIS_LIBRARY metis)
if(NOT FF_METIS_INCLUDE_DIR OR NOT FF_METIS_LIBRARY)
  ff_missing("METIS 5" libmetis-dev)
endif()
add_library(ff_metis INTERFACE)
target_include_directories(ff_metis SYSTEM INTERFACE ${FF_METIS_INCLUDE_DIR})
target_link_libraries(ff_metis INTERFACE ${FF_METIS_LIBRARY})

option(FF_BUILD_TESTS "Build the test suite" ON)
option(FF_BUILD_BENCHMARKS "Build the benchmarks" ON)
if(FF_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest QUIET)
  endif()
  if(NOT TARGET GTest::gtest_main)
    ff_missing("GoogleTest" "libgtest-dev googletest")
  endif()
  find_program(FF_XMLLINT xmllint)
  if(NOT FF_XMLLINT)
    ff_missing("xmllint" libxml2-utils)
  endif()
  find_program(FF_GMSH gmsh)
  if(NOT FF_GMSH)
    ff_missing("gmsh" gmsh)
  endif()
endif()
if(FF_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  if(NOT TARGET benchmark::benchmark)
    ff_missing("Google Benchmark" libbenchmark-dev)
  endif()
endif()
