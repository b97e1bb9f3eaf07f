# T-joint (fillet weld) inspection, issue 6: the default method, seed 002's
# pipeline for comparison, grading against limit tables, reports.
# The limit tables in resources/standards/ are data; they are compiled in so
# that the library needs no files at run time (a table can still be loaded
# from a file).
set(_wb_standards_cpp "${CMAKE_CURRENT_BINARY_DIR}/weld_standards_data.cpp")
set(_wb_standards_json
  "${PROJECT_SOURCE_DIR}/resources/standards/iso5817_fillet.json"
  "${PROJECT_SOURCE_DIR}/resources/standards/aws_d1_1_fillet.json")
add_custom_command(
  OUTPUT "${_wb_standards_cpp}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${_wb_standards_cpp} -DISO=${PROJECT_SOURCE_DIR}/resources/standards/iso5817_fillet.json
          -DAWS=${PROJECT_SOURCE_DIR}/resources/standards/aws_d1_1_fillet.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_standards.cmake
  DEPENDS ${_wb_standards_json} ${CMAKE_CURRENT_SOURCE_DIR}/embed_standards.cmake
  COMMENT "Embedding the weld standard limit tables")

add_library(weldbench_inspection STATIC
  weld_profile.cpp
  tjoint_inspection.cpp
  tjoint_paper.cpp
  weld_standards.cpp
  tjoint_report.cpp
  "${_wb_standards_cpp}"
)
target_link_libraries(weldbench_inspection PUBLIC weldbench_core weldbench_geometry PRIVATE weldbench_stages weldbench_warnings)
if(OpenMP_CXX_FOUND)
  target_link_libraries(weldbench_inspection PRIVATE OpenMP::OpenMP_CXX)
endif()
