# Static aeroelasticity: torsional divergence of a uniform clamped wing under
# strip theory, by the modal approach (modes from ff_beam).
ff_add_gtest(aeroelastic_divergence
  SOURCES test_divergence.cpp
  LIBRARIES ff_aero ff_beam
  LABELS validation TIMEOUT 60)

if(TARGET ff_aim7_modal)
  get_target_property(aim7_modal ff_aim7_modal FF_MODAL_FILE)
  ff_add_gtest(aeroelastic_missile_static
    SOURCES test_missile_static.cpp
    LIBRARIES ff_aero
    LABELS validation TIMEOUT 60
    ENVIRONMENT "FF_FLOW_RESOURCES=${PROJECT_SOURCE_DIR}/fmu_flow/resources"
                "FF_AIM7_MODAL=${aim7_modal}")
  add_dependencies(aeroelastic_missile_static ff_aim7_modal)
endif()

# The three flexible-missile systems through `flexflight run` (the paper's findings).
if(TARGET flexible_missile_flexible_ssp AND TARGET flexflight)
  ff_add_gtest(aeroelastic_flexible_missile
    SOURCES test_flexible_missile.cpp
    LIBRARIES ff_test_support ff_aero
    LABELS validation TIMEOUT 120
    ENVIRONMENT "FF_FLEXFLIGHT=$<TARGET_FILE:flexflight>"
                "FF_SSP_RIGID=$<TARGET_PROPERTY:flexible_missile_rigid_ssp,FF_SSP_FILE>"
                "FF_SSP_FLEXIBLE=$<TARGET_PROPERTY:flexible_missile_flexible_ssp,FF_SSP_FILE>"
                "FF_SSP_RIGID_BW=$<TARGET_PROPERTY:flexible_missile_rigid_bw_ssp,FF_SSP_FILE>"
                "FF_AIM7_CFD_TABLE=${PROJECT_SOURCE_DIR}/fmu_flow/resources/aim7_cfd_coefficients.csv")
  add_dependencies(aeroelastic_flexible_missile flexible_missile_rigid_ssp
    flexible_missile_flexible_ssp flexible_missile_rigid_bw_ssp flexflight)
endif()

# The flexible system with model = cfd (examples/flexible_missile/cfd.ssv), CI-sized: a few coupled
# steps on a coarse variant of the example's mesh (missile_cfd.geo at size factor 3, ~3.8k cells,
# made here by gmsh at build time).
set(missile_geo ${PROJECT_SOURCE_DIR}/examples/flexible_missile/missile_cfd.geo)
if(TARGET flexible_missile_flexible_ssp AND TARGET flexflight AND EXISTS ${missile_geo})
  set(missile_coarse ${CMAKE_CURRENT_BINARY_DIR}/missile_cfd_coarse.msh)
  add_custom_command(OUTPUT ${missile_coarse}
    COMMAND ${FF_GMSH} -3 ${missile_geo} -setnumber s 3 -format msh41 -bin -o ${missile_coarse}
    DEPENDS ${missile_geo}
    COMMENT "Meshing the coarse flexible-missile CFD mesh (s = 3) with gmsh"
    VERBATIM)
  add_custom_target(aeroelastic_missile_coarse_mesh DEPENDS ${missile_coarse})
  ff_add_gtest(aeroelastic_flexible_missile_cfd
    SOURCES test_flexible_missile_cfd.cpp
    LIBRARIES ff_test_support
    LABELS integration TIMEOUT 120
    ENVIRONMENT "FF_FLEXFLIGHT=$<TARGET_FILE:flexflight>"
                "FF_SSP_FLEXIBLE=$<TARGET_PROPERTY:flexible_missile_flexible_ssp,FF_SSP_FILE>"
                "FF_CFD_SSV=${PROJECT_SOURCE_DIR}/examples/flexible_missile/cfd.ssv"
                "FF_COARSE_MESH=${missile_coarse}")
  add_dependencies(aeroelastic_flexible_missile_cfd aeroelastic_missile_coarse_mesh
    flexible_missile_flexible_ssp flexflight)
endif()

# The long validations (label long): rigid, flexible and rigid_bw with model = cfd over 0.4 s of
# flight, periods against the strip model's and against the pitch stiffness of the same CFD's
# steady solutions (examples/flexible_missile/run_cfd_validation.sh; passes when the coupled rigid
# period is within 3 % of the pitch stiffness's and the coupled and quasi-static period ratios
# agree within 0.03; the paper's findings are printed). First order on the shipped mesh (~30 min
# on 2 cores), and second order on the refined family's coarsest mesh (191,583 tetrahedra,
# Newton-Krylov sub-iterations; ~65 min on 2 cores).
if(TARGET flexible_missile_flexible_ssp AND TARGET flexible_missile_rigid_ssp
   AND TARGET flexible_missile_rigid_bw_ssp AND TARGET flexflight)
  ff_add_command_test(aeroelastic_flexible_missile_cfd_validation
    COMMAND bash ${PROJECT_SOURCE_DIR}/examples/flexible_missile/run_cfd_validation.sh
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cfd_validation
    LABELS long TIMEOUT 3600)
  if(FF_GMSH)
    ff_add_command_test(aeroelastic_flexible_missile_cfd_second_order_validation
      COMMAND bash ${PROJECT_SOURCE_DIR}/examples/flexible_missile/run_cfd_validation.sh
              ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cfd_second_order_validation
      LABELS long TIMEOUT 10800 ENVIRONMENT SCHEME=second GMSH=${FF_GMSH})
  endif()
endif()
