# Benchmarks (Google Benchmark), label "bench": built always, not run by the
# default test command (ctest -LE bench).
find_package(benchmark REQUIRED)

add_executable(bench_stages bench_stages.cpp)
target_link_libraries(bench_stages PRIVATE weldbench_algorithms benchmark::benchmark weldbench_warnings)
add_test(NAME bench_stages COMMAND bench_stages)
set_tests_properties(bench_stages PROPERTIES LABELS bench)

# Loading a PCD, ours against pcl::io::loadPCDFile. pcl_io (which links VTK)
# is linked here only, never into the core libraries.
find_package(PCL 1.13 QUIET COMPONENTS io)
if(PCL_IO_FOUND)
  add_executable(bench_io bench_io.cpp)
  target_include_directories(bench_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(bench_io PRIVATE weldbench_algorithms ${PCL_IO_LIBRARIES} benchmark::benchmark weldbench_warnings)
  target_compile_definitions(bench_io PRIVATE WB_SHARED_DATASETS="${WB_SHARED_DATASETS}")
  add_test(NAME bench_io COMMAND bench_io)
  set_tests_properties(bench_io PROPERTIES LABELS bench)
endif()

# Hand-eye with 30 poses, ours (closed forms + Ceres) against OpenCV's closed forms.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
add_executable(bench_handeye bench_handeye.cpp)
target_include_directories(bench_handeye PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/calibration)
target_include_directories(bench_handeye SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_handeye PRIVATE weldbench_calibration ${OpenCV_LIBS} benchmark::benchmark weldbench_warnings)
add_test(NAME bench_handeye COMMAND bench_handeye)
set_tests_properties(bench_handeye PROPERTIES LABELS bench)

# The whole T-joint inspection from a raw 2.6 M-point scan, per step, ours
# against seed 002's pipeline (issue 6); prints medians.
add_executable(bench_tjoint bench_tjoint.cpp)
target_link_libraries(bench_tjoint PRIVATE weldbench_inspection weldbench_simulation weldbench_io weldbench_warnings)
add_test(NAME bench_tjoint COMMAND bench_tjoint --runs 3 --paper-runs 0)
set_tests_properties(bench_tjoint PROPERTIES LABELS bench)

# Cone-block apex fit: ours (RANSAC + Ceres) against PCL's SACMODEL_CONE on the same clusters.
add_executable(bench_cones bench_cones.cpp)
target_link_libraries(bench_cones PRIVATE weldbench_calibration weldbench_simulation benchmark::benchmark
                                          weldbench_warnings)
add_test(NAME bench_cones COMMAND bench_cones)
set_tests_properties(bench_cones PROPERTIES LABELS bench)

# Steel-mesh planning, four crossings: ours against seed 000's chain (our preset's values).
add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE weldbench_algorithms benchmark::benchmark weldbench_warnings)
target_compile_definitions(bench_mesh PRIVATE WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_mesh COMMAND bench_mesh)
set_tests_properties(bench_mesh PROPERTIES LABELS bench)

# RANSAC line and cylinder on a simulated mesh without its table, cones on simulated cone blocks: ours against PCL.
add_executable(bench_saddle bench_saddle.cpp)
target_link_libraries(bench_saddle PRIVATE weldbench_algorithms benchmark::benchmark weldbench_warnings)
add_test(NAME bench_saddle COMMAND bench_saddle)
set_tests_properties(bench_saddle PROPERTIES LABELS bench)

add_executable(bench_vgroove bench_vgroove.cpp)
target_link_libraries(bench_vgroove PRIVATE weldbench_algorithms benchmark::benchmark weldbench_warnings)
target_include_directories(bench_vgroove PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME bench_vgroove COMMAND bench_vgroove)
set_tests_properties(bench_vgroove PROPERTIES LABELS bench)

add_executable(bench_ransac_shapes bench_ransac_shapes.cpp)
target_link_libraries(bench_ransac_shapes PRIVATE weldbench_algorithms benchmark::benchmark weldbench_warnings)
add_test(NAME bench_ransac_shapes COMMAND bench_ransac_shapes)
set_tests_properties(bench_ransac_shapes PROPERTIES LABELS bench)

# The GUI benchmark (issue 3): frame times at rest and while moving, recolouring
# and a preview through the real Workbench on a 2.6 M-point scan, under Xvfb.
if(TARGET weldbench_gui)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
  add_executable(gui_frames gui_frames.cpp)
  set_target_properties(gui_frames PROPERTIES AUTOMOC ON)
  target_link_libraries(gui_frames PRIVATE weldbench_gui weldbench_simulation Qt5::Test weldbench_warnings)
  find_program(WB_XVFB_RUN xvfb-run)
  if(WB_XVFB_RUN)
    add_test(NAME bench_gui_frames COMMAND ${WB_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:gui_frames>)
  else()
    add_test(NAME bench_gui_frames COMMAND gui_frames)
  endif()
  set_tests_properties(bench_gui_frames PROPERTIES LABELS bench RESOURCE_LOCK xvfb)
endif()

# Region growing, Euclidean clusters and FPFH on the T-joint scan voxelised at
# 1 mm: ours against pcl::RegionGrowing, EuclideanClusterExtraction and FPFHEstimation (issue 3).
add_executable(bench_segmentation bench_segmentation.cpp)
target_link_libraries(bench_segmentation PRIVATE weldbench_algorithms benchmark::benchmark weldbench_warnings)
add_test(NAME bench_segmentation COMMAND bench_segmentation)
set_tests_properties(bench_segmentation PROPERTIES LABELS bench)

# Rendering a 5 MP simulated frame (issue 14: at most 2 s).
add_executable(bench_frames bench_frames.cpp)
target_link_libraries(bench_frames PRIVATE weldbench_simulation benchmark::benchmark weldbench_warnings)
add_test(NAME bench_frames COMMAND bench_frames)
set_tests_properties(bench_frames PROPERTIES LABELS bench)

# Edges and edge chains on a 5 MP frame, ours against cv::Canny (seed 001 §4.1).
add_executable(bench_edges bench_edges.cpp)
target_link_libraries(bench_edges PRIVATE weldbench_vision weldbench_simulation benchmark::benchmark weldbench_warnings)
add_test(NAME bench_edges COMMAND bench_edges)
set_tests_properties(bench_edges PROPERTIES LABELS bench)

# Matching a 2,000-point seam against 10 models (issue 18): ours (default,
# paper004) against PCL's IterativeClosestPoint on the same data.
find_package(PCL 1.13 QUIET COMPONENTS registration)
if(PCL_REGISTRATION_FOUND)
  add_executable(bench_match bench_match.cpp)
  target_include_directories(bench_match PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(bench_match SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(bench_match PRIVATE weldbench_planning ${PCL_REGISTRATION_LIBRARIES} benchmark::benchmark
                        weldbench_warnings)
  # PCL's ICP templates trip gcc 12's -Warray-bounds inside Eigen.
  target_compile_options(bench_match PRIVATE -Wno-array-bounds)
  add_test(NAME bench_match COMMAND bench_match)
  set_tests_properties(bench_match PROPERTIES LABELS bench)
endif()

# The segmentation network's accuracy on the validation frames (a report: the tables in algorithms/vision/README.md).
add_executable(segment_accuracy segment_accuracy.cpp)
target_link_libraries(segment_accuracy PRIVATE weldbench_vision weldbench_simulation weldbench_warnings)
target_compile_definitions(segment_accuracy PRIVATE WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME segment_accuracy COMMAND segment_accuracy)
set_tests_properties(segment_accuracy PROPERTIES LABELS bench)

# Recording 1,000 T-joint inspections into SQLite and into a PostgreSQL server started by the benchmark (issue 22).
add_executable(bench_production bench_production.cpp)
target_include_directories(bench_production PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_production PRIVATE weldbench_production weldbench_inspection weldbench_simulation
                                               benchmark::benchmark weldbench_warnings)
add_test(NAME bench_production COMMAND bench_production)
set_tests_properties(bench_production PROPERTIES LABELS bench)

# The Production records chart's redraw over 100,000 records (issue 22), offscreen.
if(TARGET weldbench_widgets)
  add_executable(bench_control_chart bench_control_chart.cpp)
  target_link_libraries(bench_control_chart PRIVATE weldbench_widgets benchmark::benchmark weldbench_warnings)
  add_test(NAME bench_control_chart COMMAND bench_control_chart)
  set_tests_properties(bench_control_chart PROPERTIES LABELS bench)
endif()
