# Path planning (issue 7): steel-mesh crossings against the simulator's truth,
# the paper's chain beside ours, fillet seam paths, B-splines, Squad.
wb_unit_test(test_planning
  SOURCES test_mesh_planner.cpp test_mesh_scenes.cpp test_trajectory.cpp test_fillet_seam.cpp test_saddle.cpp test_vgroove.cpp
    test_seam_match.cpp
  LIBS weldbench_planning weldbench_simulation weldbench_export)

# The pipe-saddle planner against the simulator's truth, every kind, three
# radius ratios, two noise levels (label "accuracy": the release build only,
# not the sanitizer run).
add_executable(test_saddle_accuracy test_saddle_accuracy.cpp)
target_link_libraries(test_saddle_accuracy PRIVATE weldbench_planning weldbench_simulation GTest::gtest GTest::gtest_main
                      weldbench_warnings)
target_include_directories(test_saddle_accuracy PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME saddle_accuracy COMMAND test_saddle_accuracy)
set_tests_properties(saddle_accuracy PROPERTIES LABELS accuracy)

# The V-groove planner against the simulator's truth (label "accuracy").
add_executable(test_vgroove_accuracy test_vgroove_accuracy.cpp)
target_link_libraries(test_vgroove_accuracy PRIVATE weldbench_planning weldbench_simulation GTest::gtest
                      GTest::gtest_main weldbench_warnings)
target_include_directories(test_vgroove_accuracy PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME vgroove_accuracy COMMAND test_vgroove_accuracy)
set_tests_properties(vgroove_accuracy PROPERTIES LABELS accuracy)

# Seam matching against the truth of the motion (label "accuracy").
add_executable(test_match_accuracy test_match_accuracy.cpp)
target_link_libraries(test_match_accuracy PRIVATE weldbench_planning GTest::gtest GTest::gtest_main weldbench_warnings)
target_include_directories(test_match_accuracy PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME match_accuracy COMMAND test_match_accuracy)
set_tests_properties(match_accuracy PROPERTIES LABELS accuracy)

# weldbench-cli mesh end to end (label "cli"): runs the real binary.
if(TARGET weldbench-cli)
  add_executable(test_cli_mesh test_cli_mesh.cpp)
  target_link_libraries(test_cli_mesh PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json Eigen3::Eigen
                        weldbench_warnings)
  target_include_directories(test_cli_mesh PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_cli_mesh PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
  add_dependencies(test_cli_mesh weldbench-cli)
  add_test(NAME cli_mesh COMMAND test_cli_mesh)
  set_tests_properties(cli_mesh PROPERTIES LABELS cli)

  add_executable(test_cli_saddle test_cli_saddle.cpp)
  target_link_libraries(test_cli_saddle PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                        weldbench_warnings)
  target_include_directories(test_cli_saddle PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_cli_saddle PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
  add_dependencies(test_cli_saddle weldbench-cli)
  add_test(NAME cli_saddle COMMAND test_cli_saddle)
  set_tests_properties(cli_saddle PROPERTIES LABELS cli)

  add_executable(test_cli_vgroove test_cli_vgroove.cpp)
  target_link_libraries(test_cli_vgroove PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                        weldbench_warnings)
  target_include_directories(test_cli_vgroove PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_cli_vgroove PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
  add_dependencies(test_cli_vgroove weldbench-cli)
  add_test(NAME cli_vgroove COMMAND test_cli_vgroove)
  set_tests_properties(cli_vgroove PROPERTIES LABELS cli)

  add_executable(test_cli_match test_cli_match.cpp)
  target_link_libraries(test_cli_match PRIVATE weldbench_planning GTest::gtest GTest::gtest_main
                        nlohmann_json::nlohmann_json weldbench_warnings)
  target_include_directories(test_cli_match PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_cli_match PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
  add_dependencies(test_cli_match weldbench-cli)
  add_test(NAME cli_match COMMAND test_cli_match)
  set_tests_properties(cli_match PROPERTIES LABELS cli)
endif()
