# 6-DOF rigid-body flight dynamics (plain C++ over Eigen, ARKODE and CVODE) and the
# RigidBody FMU around it.
add_library(ff_rigidbody STATIC
  src/attitude.cpp
  src/mass_properties.cpp
  src/dynamics.cpp
  src/ode_integrator.cpp
  src/cvode_integrator.cpp
  src/erk_integrator.cpp
  src/dopri_integrator.cpp
  src/propagator.cpp)
target_include_directories(ff_rigidbody PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ff_rigidbody
  PUBLIC Eigen3::Eigen
  PRIVATE ff_sundials_cvode)
# Boost.Odeint (header-only, Debian libboost-dev): the default Dormand–Prince.
find_package(Boost 1.74 REQUIRED)
target_link_libraries(ff_rigidbody PRIVATE Boost::headers)
# ARKODE (explicit Runge–Kutta), static like CVODE where SUNDIALS ships both.
if(TARGET SUNDIALS::arkode_static AND TARGET SUNDIALS::cvode_static)
  target_link_libraries(ff_rigidbody PRIVATE SUNDIALS::arkode_static)
elseif(TARGET SUNDIALS::arkode_shared)
  target_link_libraries(ff_rigidbody PRIVATE SUNDIALS::arkode_shared)
else()
  message(FATAL_ERROR "flexflight: SUNDIALS ARKODE not found (Debian package libsundials-dev)")
endif()
ff_target_warnings(ff_rigidbody)

# The FMU joins once the export layer (cmake/AddFmu.cmake) is there.
if(COMMAND add_fmu)
  add_fmu(RigidBody IDENTIFIER RigidBody
    SOURCES fmu/rigidbody_model.cpp
    LIBRARIES ff_rigidbody)
endif()
