# The production record (issue 22): jobs, the watched folder, the results
# database (SQLite embedded, PostgreSQL for a plant), SPC. No Qt, no VTK.
find_package(PkgConfig REQUIRED)
pkg_check_modules(WB_SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)
pkg_check_modules(WB_LIBPQ REQUIRED IMPORTED_TARGET GLOBAL libpq)

add_library(weldbench_production STATIC
  job.cpp
  postgres_store.cpp
  result_flattening.cpp
  results_store.cpp
  scan_folder.cpp
  sha256.cpp
  spc.cpp
  spc_report.cpp
  sqlite_store.cpp
)
target_include_directories(weldbench_production PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldbench_production PUBLIC weldbench_core weldbench_inspection nlohmann_json::nlohmann_json
                                           PRIVATE PkgConfig::WB_SQLITE3 PkgConfig::WB_LIBPQ weldbench_warnings)
