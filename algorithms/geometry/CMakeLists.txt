# Geometry: one model per shape (distance, minimal sample, least-squares
# refit) and the one RANSAC engine (ransac.h, header-only). No Qt, no VTK,
# no PCL: Eigen and the core's errors and progress only.
add_library(weldbench_geometry STATIC
  plane_model.cpp
  line_model.cpp
  circle_model.cpp
  sphere_model.cpp
  cylinder_model.cpp
  cone_model.cpp
)
target_link_libraries(weldbench_geometry PUBLIC weldbench_core PRIVATE weldbench_warnings)
set_target_properties(weldbench_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)
