# Test layers (DESIGN §9): ctest labels unit, cli, gui, bench.
find_package(GTest REQUIRED)

# The real data the tests read: tests/data, with its README of sources and licences.
set(WB_SHARED_DATASETS "${PROJECT_SOURCE_DIR}/tests/data")

# wb_unit_test(NAME SOURCES ... LIBS ...): a GoogleTest executable, label "unit".
function(wb_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main weldbench_warnings)
  target_compile_definitions(${name} PRIVATE
    WB_SHARED_DATASETS="${WB_SHARED_DATASETS}"
    WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit)
  set_property(GLOBAL APPEND PROPERTY WB_UNIT_TESTS ${name})
endfunction()

if(WELDBENCH_BUILD_TESTS)
  add_subdirectory(unit)
  add_subdirectory(cli)
  if(WELDBENCH_BUILD_GUI)
    add_subdirectory(gui)
  endif()
endif()
if(WELDBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WELDBENCH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# `unit_tests` builds every unit-test executable and nothing else (the
# sanitizer job builds only these, not the CLI or the benchmarks).
get_property(_wb_unit_tests GLOBAL PROPERTY WB_UNIT_TESTS)
if(_wb_unit_tests)
  add_custom_target(unit_tests DEPENDS ${_wb_unit_tests})
endif()
