# The Flow FMU. Its default case (the ARL finned projectile) ships in
# resources/: body, fins and drag tables from fmu_flow/resources/, and the
# coefficient table, written at build time from them by the strip model.
set(flow_res ${CMAKE_CURRENT_SOURCE_DIR}/../resources)
set(arl_coefficients ${CMAKE_CURRENT_BINARY_DIR}/arl_finner_coefficients.csv)
add_custom_command(OUTPUT ${arl_coefficients}
  COMMAND flexflight-strip-table --body ${flow_res}/arl_finner_body.csv
          --fins ${flow_res}/arl_finner_fins.csv --drag ${flow_res}/arl_finner_drag.csv
          --diameter 0.010641 --x-cg 0.09211
          --mach 0.5,0.8,0.9,1.1,1.2,1.5,2.0,2.5,2.6,2.7,2.8,2.9,3.0,3.1,3.2,3.5,4.0
          -o ${arl_coefficients}
  DEPENDS flexflight-strip-table ${flow_res}/arl_finner_body.csv
          ${flow_res}/arl_finner_fins.csv ${flow_res}/arl_finner_drag.csv
  COMMENT "Writing the ARL finner's coefficient table from the strip model"
  VERBATIM)

# The AIM-7-like modal data (fmu_modal) ship too, for the strip model's
# elastic terms of the flexible-missile case (examples/flexible_missile).
set(flow_modal_files "")
set(flow_modal_depends "")
if(TARGET ff_aim7_modal)
  get_target_property(flow_aim7_modal ff_aim7_modal FF_MODAL_FILE)
  set(flow_modal_files ${flow_aim7_modal})
  set(flow_modal_depends DEPENDS ff_aim7_modal)
endif()

# The default CFD mesh (model = cfd), made by gmsh from resources/flow_cfd_body.geo at build
# time (no .msh is kept in the sources).
if(NOT FF_GMSH)
  find_program(FF_GMSH gmsh REQUIRED)
endif()
set(flow_cfd_mesh ${CMAKE_CURRENT_BINARY_DIR}/flow_cfd_body.msh)
add_custom_command(OUTPUT ${flow_cfd_mesh}
  COMMAND ${FF_GMSH} -3 ${flow_res}/flow_cfd_body.geo -format msh41 -o ${flow_cfd_mesh}
  DEPENDS ${flow_res}/flow_cfd_body.geo
  COMMENT "Meshing the Flow FMU's default CFD body with gmsh"
  VERBATIM)

# The examples' CFD meshes (model = cfd in examples/arl_finner and examples/flexible_missile)
# ship in Flow.fmu too, so that their systems run with model = cfd by setting mesh_file: each
# example folder keeps a <name>_cfd.geo, meshed here at build time.
set(flow_example_geos
  ${PROJECT_SOURCE_DIR}/examples/arl_finner/arl_finner_cfd.geo
  ${PROJECT_SOURCE_DIR}/examples/flexible_missile/missile_cfd.geo)
foreach(geo IN LISTS flow_example_geos)
  if(NOT EXISTS ${geo})
    continue()
  endif()
  get_filename_component(geo_name ${geo} NAME_WE)
  set(msh ${CMAKE_CURRENT_BINARY_DIR}/${geo_name}.msh)
  add_custom_command(OUTPUT ${msh}
    COMMAND ${FF_GMSH} -3 ${geo} -format msh41 -bin -o ${msh}
    DEPENDS ${geo}
    COMMENT "Meshing ${geo_name} (model = cfd example) with gmsh"
    VERBATIM)
  list(APPEND flow_cfd_mesh ${msh})
endforeach()

add_fmu(Flow IDENTIFIER Flow
  SOURCES flow_model.cpp flow_model_cfd.cpp cfd_job_client.cpp job_process.cpp
  LIBRARIES ff_aero ff_cfd_flow ff_cfd_job
  RESOURCES ${flow_res}
  RESOURCE_FILES ${arl_coefficients} ${flow_cfd_mesh} ${flow_modal_files}
  ${flow_modal_depends})

# cfd_ranks > 1 starts flexflight-cfd --serve: with cfd_server empty and no FLEXFLIGHT_CFD in the
# environment, the build tree's, when it exists (cfd_job_client.cpp).
target_compile_definitions(Flow_model PRIVATE
  FF_FLEXFLIGHT_CFD_BUILD="$<TARGET_FILE:flexflight-cfd>")
