# Production records (issue 22): SPC by hand.
wb_unit_test(test_production SOURCES test_spc.cpp LIBS weldbench_production)

# weldbench-cli spc end to end (label "cli").
if(TARGET weldbench-cli)
  add_executable(test_spc_cli test_spc_cli.cpp)
  target_link_libraries(test_spc_cli PRIVATE weldbench_production GTest::gtest GTest::gtest_main weldbench_warnings)
  target_compile_definitions(test_spc_cli PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
  add_dependencies(test_spc_cli weldbench-cli)
  add_test(NAME cli_spc COMMAND test_spc_cli)
  set_tests_properties(cli_spc PROPERTIES LABELS cli)
endif()
