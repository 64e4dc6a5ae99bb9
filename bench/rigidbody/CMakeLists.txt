# One doStep of 1e-5 s of a body rolling at 2500 rad/s (the ARL projectile's
# roll rate), Runge–Kutta (Odeint, ARKODE) vs Adams vs BDF: in the library, and
# through the FMU's C API.
add_executable(bench_rigidbody bench_dostep.cpp)
target_link_libraries(bench_rigidbody PRIVATE ff_rigidbody benchmark::benchmark)
ff_target_warnings(bench_rigidbody)

if(TARGET RigidBody_fmu AND TARGET ff_fmu_import)
  target_sources(bench_rigidbody PRIVATE bench_fmu_dostep.cpp)
  target_link_libraries(bench_rigidbody PRIVATE ff_fmu_import)
  target_compile_definitions(bench_rigidbody PRIVATE FF_RIGIDBODY_FMU="${FF_FMU_OUTPUT_DIR}/RigidBody.fmu")
  add_dependencies(bench_rigidbody RigidBody_fmu)
endif()
