# Flow: the CFD solver library and command (more of fmu_flow joins later).
add_subdirectory(cfd)
add_subdirectory(aero)
add_subdirectory(motion)
add_subdirectory(cfd_flow)
add_subdirectory(cfd_job)
