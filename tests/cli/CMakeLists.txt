# CLI tests: run the real weldbench-cli binary (label "cli").
add_executable(test_cli test_cli.cpp test_cli_outputs.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json weldbench_warnings)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_cli PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
add_dependencies(test_cli weldbench-cli)
add_test(NAME cli COMMAND test_cli)
set_tests_properties(cli PROPERTIES LABELS cli)
