# The calibration library (DESIGN §2): hand-eye, camera/target pose
# estimation, stereo calibration, pose files. Uses weldbench_core, Ceres, OpenCV, Eigen; no Qt, no VTK.
find_package(Ceres REQUIRED)
# Debian 12's OpenCV 4.6: aruco is a contrib module (ChArUco); features2d holds
# the blob detector for circle grids. objdetect is not needed.
find_package(OpenCV REQUIRED COMPONENTS core calib3d features2d imgproc imgcodecs aruco)

add_library(weldbench_calibration STATIC
  pose/rigid.cpp
  pose/pose_csv.cpp
  target/grid_target.cpp
  handeye/handeye.cpp
  handeye/handeye_ceres.cpp
  handeye/handeye_ceres.h
  handeye/handeye_images.cpp
  handeye/handeye_io.cpp
  handeye/handeye_points.cpp
  plan_frame.cpp
  stereo/stereo_calibration.cpp
)
target_link_libraries(weldbench_calibration
  PUBLIC weldbench_core weldbench_planning weldbench_vision Eigen3::Eigen
  PRIVATE Ceres::ceres ${OpenCV_LIBS} weldbench_warnings)
target_include_directories(weldbench_calibration SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_subdirectory(ucs)
