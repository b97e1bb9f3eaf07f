# Path planning: the plan data model (DESIGN §4), the steel-mesh planner
# (seed 000), the fillet seam planner, the pipe-saddle planner and the
# trajectory tools (seed 001).
add_library(weldbench_planning STATIC
  plan.cpp
  cylinder_fit.cpp
  mesh_planner.cpp
  mesh_paper_chain.cpp
  fillet_seam_planner.cpp
  torch_frame.cpp
  pipe_intersection.cpp
  saddle_planner.cpp
  bead_layout.cpp
  vgroove_planner.cpp
  seam_model_library.cpp
  seam_matcher.cpp
  trajectory/bspline.cpp
  trajectory/squad.cpp
  trajectory/saddle_curve.cpp
)
# weldbench_stages: the background plane (RANSAC), and the paper's chain
# runs our pass-through, RANSAC plane and radius outlier stages.
target_link_libraries(weldbench_planning PUBLIC weldbench_core weldbench_geometry PRIVATE weldbench_stages weldbench_warnings)
