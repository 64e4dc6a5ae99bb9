# ff_cfd_job: the wire between a Flow FMU with cfd_ranks > 1 and its CFD job
# (flexflight-cfd --serve): length-prefixed messages over a Unix-domain socket and their
# payloads. No MPI and no FMI code: both the FMU and the server link it.
add_library(ff_cfd_job STATIC src/channel.cpp src/messages.cpp)
target_include_directories(ff_cfd_job PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ff_cfd_job PUBLIC ff_cfd_flow)
target_compile_features(ff_cfd_job PUBLIC cxx_std_20)
ff_target_warnings(ff_cfd_job)
