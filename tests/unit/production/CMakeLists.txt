# The production record (issue 22): checksums, flattening, jobs, the watched
# folder, the results store on SQLite and on a real PostgreSQL server the test
# starts itself (pg_server.h; never skipped).
wb_unit_test(test_production SOURCES test_production.cpp test_spc.cpp LIBS weldbench_production PkgConfig::WB_SQLITE3)
target_include_directories(test_production PRIVATE ${PROJECT_SOURCE_DIR})

# run-job and watch end to end, the real binary (label "cli").
if(TARGET weldbench-cli)
  add_executable(test_cli_production test_cli_production.cpp)
  target_link_libraries(test_cli_production PRIVATE weldbench_production GTest::gtest GTest::gtest_main
                                                    weldbench_warnings)
  target_include_directories(test_cli_production PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_cli_production PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
  add_dependencies(test_cli_production weldbench-cli)
  add_test(NAME cli_production COMMAND test_cli_production)
  set_tests_properties(cli_production PROPERTIES LABELS cli)
endif()

# weldbench-cli spc end to end (label "cli").
if(TARGET weldbench-cli)
  add_executable(test_spc_cli test_spc_cli.cpp)
  target_link_libraries(test_spc_cli PRIVATE weldbench_production GTest::gtest GTest::gtest_main weldbench_warnings)
  target_compile_definitions(test_spc_cli PRIVATE WB_CLI="$<TARGET_FILE:weldbench-cli>")
  add_dependencies(test_spc_cli weldbench-cli)
  add_test(NAME cli_spc COMMAND test_spc_cli)
  set_tests_properties(cli_spc PROPERTIES LABELS cli)
endif()
