# test_vision: camera model, image, depth, frame and stereo files. OpenCV's
# own projectPoints and image codecs and PCL's reader (pcl_io, linked into
# this test only) are the independent peers.
find_package(PCL 1.13 QUIET COMPONENTS common io)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs calib3d)
wb_unit_test(test_vision
  SOURCES
    test_camera_intrinsics.cpp
    test_frame_io.cpp
    test_edges.cpp
    test_edge_chains.cpp
    test_weld_skeleton.cpp
  LIBS weldbench_vision weldbench_io ${OpenCV_LIBS} ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
target_include_directories(test_vision PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/io)
target_include_directories(test_vision SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# The mono seam against the simulator's truth (seed 001 Table 4).
wb_unit_test(test_seam SOURCES test_seam_accuracy.cpp test_bundled_frames.cpp test_stereo_seam.cpp LIBS weldbench_vision weldbench_simulation)

# The segmentation network (issue 19): its input, the shipped model against torch,
# bad model files; and its accuracy on the fixed validation frames.
wb_unit_test(test_segment SOURCES test_weld_segmenter.cpp LIBS weldbench_vision weldbench_simulation)
