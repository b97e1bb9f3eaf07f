# weldbench-cli must not link VTK or Qt Widgets (DESIGN §2).
add_executable(weldbench-cli
  main.cpp
  cli_common.cpp
  cmd_info.cpp
  cmd_filter.cpp
  cmd_simulate.cpp
  cmd_export.cpp
  cmd_tjoint.cpp
  cmd_handeye.cpp
  cmd_transform.cpp
  cmd_mesh.cpp
  cmd_ucs.cpp
  cmd_seam.cpp
  cmd_stereo_calibrate.cpp
  cmd_saddle.cpp
  cmd_vgroove.cpp
  cmd_match.cpp
  cmd_segment.cpp
  plan_frame_options.cpp
  cmd_production.cpp
  cmd_spc.cpp
)
target_link_libraries(weldbench-cli PRIVATE weldbench_algorithms weldbench_warnings)
target_link_libraries(weldbench-cli PRIVATE weldbench_calibration weldbench_production)
target_compile_definitions(weldbench-cli PRIVATE WB_VERSION="${PROJECT_VERSION}")
install(TARGETS weldbench-cli RUNTIME DESTINATION bin)
