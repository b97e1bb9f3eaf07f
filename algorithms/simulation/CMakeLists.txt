# The scan simulator (DESIGN §5): analytic parts ray-cast from one camera.
add_library(weldbench_simulation STATIC
  scan_simulator.cpp
  sim_geometry.cpp
  shape_tjoint.cpp
  shape_mesh.cpp
  shape_cones.cpp
  shape_saddle.cpp
  shape_vgroove.cpp
  shape_pipe.cpp
  shape_narrow_seam.cpp
  shape_curved_vgroove.cpp
  frame_simulator.cpp
)
# Frames use the one camera model (vision/camera_intrinsics.h) and OpenCV images.
target_link_libraries(weldbench_simulation PUBLIC weldbench_core weldbench_vision PRIVATE weldbench_warnings)
if(OpenMP_CXX_FOUND)
  target_link_libraries(weldbench_simulation PRIVATE OpenMP::OpenMP_CXX)
endif()
