wb_unit_test(test_simulation SOURCES test_simulation.cpp LIBS weldbench_simulation)
if(OpenMP_CXX_FOUND)
  # For the test that the cloud does not depend on the number of threads.
  target_link_libraries(test_simulation PRIVATE OpenMP::OpenMP_CXX)
endif()

wb_unit_test(test_frames SOURCES test_frames.cpp LIBS weldbench_simulation)
if(OpenMP_CXX_FOUND)
  target_link_libraries(test_frames PRIVATE OpenMP::OpenMP_CXX)
endif()
