# Image work (DESIGN §4.1): camera model, image/depth/frame I/O, and the image
# stages of the seam pipelines. OpenCV's core, imgproc, imgcodecs, calib3d,
# dnn (the segmentation network) and ximgproc (contrib: Zhang-Suen thinning)
# only; no Qt, no VTK.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d dnn ximgproc)

# The shipped segmentation network, compiled in (weld_segmenter.h).
set(_wb_weld_model "${PROJECT_SOURCE_DIR}/resources/models/weld_unet.onnx")
set(_wb_weld_model_cpp "${CMAKE_CURRENT_BINARY_DIR}/weld_model_data.cpp")
add_custom_command(
  OUTPUT "${_wb_weld_model_cpp}"
  COMMAND ${CMAKE_COMMAND} -DMODEL=${_wb_weld_model} -DOUT=${_wb_weld_model_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_model.cmake
  DEPENDS ${_wb_weld_model} ${CMAKE_CURRENT_SOURCE_DIR}/embed_model.cmake
  COMMENT "Embedding the shipped weld segmentation network")
add_library(weldbench_vision STATIC
  camera_intrinsics.cpp
  frame_io.cpp
  edges.cpp
  edge_chains.cpp
  seam_lift.cpp
  stereo_seam.cpp
  weld_skeleton.cpp
  weld_segmenter.cpp
  "${_wb_weld_model_cpp}"
)
target_link_libraries(weldbench_vision PUBLIC weldbench_core weldbench_planning ${OpenCV_LIBS} PRIVATE weldbench_io weldbench_warnings)
target_include_directories(weldbench_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
