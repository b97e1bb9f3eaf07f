# Production records (issue 22): Qt-free.
add_library(weldbench_production STATIC
  spc.cpp
  spc_report.cpp
)
target_include_directories(weldbench_production PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldbench_production PUBLIC weldbench_core weldbench_inspection PRIVATE weldbench_warnings)
