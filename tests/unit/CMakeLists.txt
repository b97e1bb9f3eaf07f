wb_unit_test(test_core SOURCES test_params.cpp test_param_keys.cpp test_recipe.cpp test_session_file.cpp test_include_graph.cpp test_cloud.cpp test_atomic_file.cpp test_json_input.cpp LIBS weldbench_core weldbench_recipe)

# One folder per area, each with its own CMakeLists.txt.
foreach(area io geometry stages simulation calibration export planning inspection ucs vision production)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
