# The production record (issue 22): checksums, flattening, jobs, the watched
# folder, the results store on SQLite and on a real PostgreSQL server the test
# starts itself (pg_server.h; never skipped).
wb_unit_test(test_production SOURCES test_production.cpp LIBS weldbench_production)
target_include_directories(test_production PRIVATE ${PROJECT_SOURCE_DIR})
