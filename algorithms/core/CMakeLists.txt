add_library(weldbench_core STATIC
  atomic_file.cpp
  cloud.cpp
  error.cpp
  json_input.cpp
  json_output.cpp
  number_text.cpp
  params.cpp
  pose_convention.cpp
  stage.cpp
)
target_include_directories(weldbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(weldbench_core PUBLIC weldbench_pcl nlohmann_json::nlohmann_json PRIVATE weldbench_warnings)
set_target_properties(weldbench_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
