# Cone-block user-frame (UCS) calibration (seed 003 §3.1, issue 5): finds the
# blocks with the algorithms' stages, fits each cone (RANSAC start, Ceres
# refinement), builds the three-point user frame and matches it to the robot.
target_sources(weldbench_calibration PRIVATE
  cone_ransac.cpp
  cone_refine.cpp
  block_finder.cpp
  ucs_frame.cpp
  taught_points.cpp
  ucs_calibration.cpp
)
# The stages (plane, clusters) and recipes (the paper's chain as a preset).
target_link_libraries(weldbench_calibration PUBLIC weldbench_recipe weldbench_stages weldbench_geometry)
