# CLI tests: run the real weldbench-cli binary (label "cli").
# OpenCV's cv::imwrite makes the frame tests' images, independently of our writers.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_executable(test_cli test_cli.cpp test_cli_outputs.cpp test_cli_frames.cpp test_cli_segment.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json ${OpenCV_LIBS}
                                       weldbench_warnings)
target_include_directories(test_cli SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_cli PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>"
                                           WB_SHARED_DATASETS="${WB_SHARED_DATASETS}"
                                           WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli weldbench-cli)
add_test(NAME cli COMMAND test_cli)
set_tests_properties(cli PROPERTIES LABELS cli)
