# Calibration: hand-eye solvers, pose files, targets in images (label "unit"),
# and the handeye/transform commands on the real weldbench-cli (label "cli").
find_package(OpenCV REQUIRED COMPONENTS core calib3d imgproc imgcodecs aruco)

wb_unit_test(test_calibration
  SOURCES test_handeye.cpp test_pose_files.cpp test_handeye_images.cpp test_handeye_points.cpp test_plan_frame.cpp
           test_stereo_calibration.cpp board_render.h
  LIBS weldbench_calibration ${OpenCV_LIBS})
target_include_directories(test_calibration SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The handeye and transform commands on the real binary (label "cli").
add_executable(test_handeye_cli test_handeye_cli.cpp test_stereo_calibrate_cli.cpp)
target_link_libraries(test_handeye_cli PRIVATE weldbench_calibration ${OpenCV_LIBS} GTest::gtest GTest::gtest_main
  nlohmann_json::nlohmann_json weldbench_warnings)
target_include_directories(test_handeye_cli SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(test_handeye_cli PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
add_dependencies(test_handeye_cli weldbench-cli)
add_test(NAME cli_handeye COMMAND test_handeye_cli)
set_tests_properties(cli_handeye PROPERTIES LABELS cli)
