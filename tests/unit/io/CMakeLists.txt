# test_io: the cloud readers and writers. PCL's own reader (pcl_io, which
# links VTK) is linked into this test only, as an independent peer to compare
# with; the library itself never links it.
find_package(PCL 1.13 QUIET COMPONENTS common io)
wb_unit_test(test_io
  SOURCES
    test_io_roundtrip.cpp
    test_io_pcl_files.cpp
    test_io_pcd.cpp
    test_io_ply.cpp
    test_io_text.cpp
    test_io_errors.cpp
    test_io_unusable_points.cpp
    test_io_organised.cpp
  LIBS weldbench_io ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
target_include_directories(test_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
