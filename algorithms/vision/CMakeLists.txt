# Image work (DESIGN §4.1): camera model, image/depth/frame I/O, and the image
# stages of the seam pipelines. OpenCV's core, imgproc, imgcodecs, calib3d,
# dnn and ximgproc (contrib: Zhang-Suen thinning) only; no Qt, no VTK.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d ximgproc)
add_library(weldbench_vision STATIC
  camera_intrinsics.cpp
  frame_io.cpp
  edges.cpp
  edge_chains.cpp
  seam_lift.cpp
  stereo_seam.cpp
  weld_skeleton.cpp
)
target_link_libraries(weldbench_vision PUBLIC weldbench_core weldbench_planning ${OpenCV_LIBS} PRIVATE weldbench_io weldbench_warnings)
target_include_directories(weldbench_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
