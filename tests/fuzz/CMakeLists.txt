# libFuzzer targets (clang; preset "fuzz"). Each reads untrusted user text.
# The libraries are compiled with -fsanitize=fuzzer-no-link by the preset;
# only the fuzz executables link the fuzzer's main.
function(wb_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets ${name})
endfunction()
add_custom_target(fuzz_targets)

wb_fuzz_target(fuzz_recipe_parser weldbench_recipe)
wb_fuzz_target(fuzz_text_cloud_reader weldbench_io)
wb_fuzz_target(fuzz_pcd_ply_reader weldbench_io)
wb_fuzz_target(fuzz_plan_parser weldbench_planning)
wb_fuzz_target(fuzz_seam_model_library weldbench_planning)
# The pose CSV reader alone, without the rest of the calibration library
# (OpenCV, Ceres), to keep the fuzz build small.
wb_fuzz_target(fuzz_pose_csv weldbench_core)
target_sources(fuzz_pose_csv PRIVATE ${PROJECT_SOURCE_DIR}/calibration/pose/pose_csv.cpp
                                     ${PROJECT_SOURCE_DIR}/calibration/pose/rigid.cpp)
# Intrinsics and stereo YAML, image headers (issue 14).
wb_fuzz_target(fuzz_frame_files weldbench_vision)
# The production job file (issue 22).
wb_fuzz_target(fuzz_job_file weldbench_production)
