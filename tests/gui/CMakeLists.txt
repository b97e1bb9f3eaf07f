# GUI tests (label "gui"): the real widgets and MainWindow, driven with QTest
# under Xvfb. VTK renders with Mesa's software renderer there.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test)
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(STATUS "xvfb-run not found: the GUI tests will need a display")
endif()

# Screenshots the tests save, to be looked at (and compared in later tests).
set(WB_GUI_SCREENSHOT_DIR ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
file(MAKE_DIRECTORY ${WB_GUI_SCREENSHOT_DIR})

# Runs a command under its own Xvfb server (-a: a free display number), of
# 1600 x 1000 unless SCREEN <width>x<height> says otherwise.
function(wb_add_gui_test name)
  cmake_parse_arguments(PARSE_ARGV 1 GUI "" "SCREEN" "")
  if(NOT GUI_SCREEN)
    set(GUI_SCREEN 1600x1000)
  endif()
  if(XVFB_RUN)
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 ${GUI_SCREEN}x24" ${GUI_UNPARSED_ARGUMENTS})
  else()
    add_test(NAME ${name} COMMAND ${GUI_UNPARSED_ARGUMENTS})
  endif()
  # xvfb-run -a picks a free display, but two starting at once can pick the
  # same one: the GUI tests take turns (other tests still run beside them).
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 300 RESOURCE_LOCK xvfb)
endfunction()

function(wb_gui_test_executable name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE weldbench_gui Qt5::Test weldbench_warnings)
  target_compile_definitions(${name} PRIVATE WB_GUI_SCREENSHOT_DIR="${WB_GUI_SCREENSHOT_DIR}")
endfunction()

# The job runner every page starts its work with: finish, failure, cancel, throttled progress.
wb_gui_test_executable(test_gui_job_runner test_job_runner.cpp)
wb_add_gui_test(gui_job_runner $<TARGET_FILE:test_gui_job_runner>)

wb_gui_test_executable(test_gui_cloud_view test_cloud_view.cpp gui_test_support.cpp gui_test_support.h)
wb_add_gui_test(gui_cloud_view $<TARGET_FILE:test_gui_cloud_view>)
wb_gui_test_executable(test_gui_mainwindow test_main_window.cpp gui_test_support.cpp gui_test_support.h)
# Help > Quick start opens the source tree's README.
target_compile_definitions(test_gui_mainwindow PRIVATE WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wb_add_gui_test(gui_mainwindow $<TARGET_FILE:test_gui_mainwindow>)
wb_gui_test_executable(test_gui_workbench test_workbench.cpp gui_test_support.cpp gui_test_support.h)
# The recipe round trip runs the real command-line tool.
target_compile_definitions(test_gui_workbench PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>")
add_dependencies(test_gui_workbench weldbench-cli)
wb_add_gui_test(gui_workbench $<TARGET_FILE:test_gui_workbench>)
# Limits, boxes and thresholds that follow the scan (issue 21 item 3).
wb_gui_test_executable(test_gui_data_defaults test_data_defaults.cpp gui_test_support.cpp gui_test_support.h)
wb_add_gui_test(gui_data_defaults $<TARGET_FILE:test_gui_data_defaults>)
# RANSAC models (lines in a row, cylinder) on a simulated mesh, the colour bar, the cluster table.
wb_gui_test_executable(test_gui_workbench_models test_workbench_models.cpp gui_test_support.cpp gui_test_support.h
                       view_projection.h)
wb_add_gui_test(gui_workbench_models $<TARGET_FILE:test_gui_workbench_models>)

# weldbench --screenshot on a known scan, checked by gui_test_tool.
add_executable(gui_test_tool gui_test_tool.cpp gui_test_support.cpp gui_test_support.h)
target_link_libraries(gui_test_tool PRIVATE weldbench_algorithms Qt5::Gui weldbench_warnings)
target_compile_definitions(gui_test_tool PRIVATE WB_GUI_SCREENSHOT_DIR="${WB_GUI_SCREENSHOT_DIR}")
wb_add_gui_test(gui_screenshot ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:gui_test_tool> -DWELDBENCH=$<TARGET_FILE:weldbench>
  -DOUT_DIR=${WB_GUI_SCREENSHOT_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cmake)

# The hand-eye page: a simulated set calibrated on the worker thread, the residual table, a screenshot.
wb_gui_test_executable(test_gui_handeye_page test_handeye_page.cpp gui_test_support.cpp gui_test_support.h)
wb_add_gui_test(gui_handeye_page $<TARGET_FILE:test_gui_handeye_page>)

# The robot program export dialog: preview, save, refusals.
wb_gui_test_executable(test_gui_export_dialog test_export_dialog.cpp)
target_compile_definitions(test_gui_export_dialog PRIVATE WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wb_add_gui_test(gui_export_dialog $<TARGET_FILE:test_gui_export_dialog>)

# The weld path planning page: a simulated mesh planned from the Tools menu, checked against the truth.
wb_gui_test_executable(test_gui_planning_page test_planning_page.cpp gui_test_support.cpp gui_test_support.h)
# The robot frame: a program exported from the page against the real mesh --hand-eye --pose, then export.
target_compile_definitions(test_gui_planning_page PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>")
add_dependencies(test_gui_planning_page weldbench-cli)
wb_add_gui_test(gui_planning_page $<TARGET_FILE:test_gui_planning_page>)
# The pipe-intersection planner on the planning page: the bundled pipe frame, the kind against its truth, the CLI's numbers.
wb_gui_test_executable(test_gui_saddle_page test_saddle_page.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_saddle_page PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>"
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_saddle_page weldbench-cli)
wb_add_gui_test(gui_saddle_page $<TARGET_FILE:test_gui_saddle_page>)
# The V-groove planner on the planning page: the bundled groove scan, beads, sections and the plan against the CLI's.
wb_gui_test_executable(test_gui_vgroove_page test_vgroove_page.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_vgroove_page PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>"
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_vgroove_page weldbench-cli)
wb_add_gui_test(gui_vgroove_page $<TARGET_FILE:test_gui_vgroove_page>)
# Match to CAD on the planning page: an observed seam made by hand against a two-model library, the placement against the known motion.
wb_gui_test_executable(test_gui_match_page test_match_page.cpp gui_test_support.cpp gui_test_support.h)
wb_add_gui_test(gui_match_page $<TARGET_FILE:test_gui_match_page>)
# The weld seam in an image (issue 19 item 6): the bundled pipe frame through the network from the Tools menu,
# the shown mask against the one weldbench-cli segment writes, a bad model and a missing image refused.
wb_gui_test_executable(test_gui_segment_page test_segment_page.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_segment_page PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>"
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_segment_page weldbench-cli)
wb_add_gui_test(gui_segment_page $<TARGET_FILE:test_gui_segment_page>)
# Production records (issue 22 §3): the bundled drifting T-joint records charted from the Tools menu, against the
# CLI's spc (limits, flags, capability, CSV), a flagged point's report, refusals.
wb_gui_test_executable(test_gui_production_page test_production_page.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_production_page PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>"
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_production_page weldbench-cli)
wb_add_gui_test(gui_production_page $<TARGET_FILE:test_gui_production_page>)
# Tools > Seam from images (issue 15 item 8): a rendered pipe frame opened in the main window, the seam found on the
# page against weldbench-cli seam (whole image, a drawn rectangle, the grey rule, paper001), the live edge preview,
# refusals, the CSV and the hand-off to the pipe-intersection planner against saddle --seam.
wb_gui_test_executable(test_gui_seam_page test_seam_page.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_seam_page PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>"
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_seam_page weldbench-cli)
wb_add_gui_test(gui_seam_page $<TARGET_FILE:test_gui_seam_page>)
# The image view of a frame beside the 3-D view (issue 14 item 5): the pipe frame opened through the main window, a
# clicked pixel's point against the PCD's, a picked point's pixel against K p, a simulated stereo pair rectified.
wb_gui_test_executable(test_gui_frame_view test_frame_view.cpp gui_test_support.cpp gui_test_support.h view_projection.h)
target_compile_definitions(test_gui_frame_view PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>"
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_frame_view weldbench-cli)
wb_add_gui_test(gui_frame_view $<TARGET_FILE:test_gui_frame_view>)
# The cone-block UCS page: a simulated scene calibrated through the controls, the tables, the drawing, saving, refusals.
wb_gui_test_executable(test_gui_ucs_page test_ucs_page.cpp gui_test_support.cpp gui_test_support.h)
target_link_libraries(test_gui_ucs_page PRIVATE weldbench_simulation)
wb_add_gui_test(gui_ucs_page $<TARGET_FILE:test_gui_ucs_page>)
# Recipes, presets, the layer tree and sessions in the real MainWindow: the
# papers' preset against weldbench-cli, undo, save/open, crash recovery.
wb_gui_test_executable(test_gui_session test_session.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_session PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>"
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_gui_session weldbench-cli)
wb_add_gui_test(gui_session $<TARGET_FILE:test_gui_session>)
# The T-joint inspection page: simulated welds with known legs, scrubbed and graded; reports written.
wb_gui_test_executable(test_gui_inspection_page test_inspection_page.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_inspection_page PRIVATE WB_CLI_PATH="$<TARGET_FILE:weldbench-cli>")
add_dependencies(test_gui_inspection_page weldbench-cli)
wb_add_gui_test(gui_inspection_page $<TARGET_FILE:test_gui_inspection_page>)

# Issue 21, item 7: save a layer as a cloud, ask before a new scan drops the
# layers, save dialogs beside the scan with a proposed name.
wb_gui_test_executable(test_gui_everyday_actions test_everyday_actions.cpp gui_test_support.cpp gui_test_support.h)
target_link_libraries(test_gui_everyday_actions PRIVATE weldbench_simulation)
wb_add_gui_test(gui_everyday_actions $<TARGET_FILE:test_gui_everyday_actions>)

# View comfort: point picking and distances, the scale bar (issue 3, item 8).
# A parameter panel as a hand uses it: the wheel changes an editor only when it has the focus (issue 21 item 4).
wb_gui_test_executable(test_gui_stage_panel_input test_stage_panel_input.cpp)
wb_add_gui_test(gui_stage_panel_input $<TARGET_FILE:test_gui_stage_panel_input>)
wb_gui_test_executable(test_gui_view_comfort test_view_comfort.cpp gui_test_support.cpp gui_test_support.h view_projection.h)
wb_add_gui_test(gui_view_comfort $<TARGET_FILE:test_gui_view_comfort>)

# The main window at 1024 x 700, 1280 x 800 and 1920 x 1080 (issue 21, item 6): the view's share of the width, the
# Scan dock no larger than its content, Apply and the layer list in sight with the RANSAC plane panel chosen.
wb_gui_test_executable(test_gui_layouts test_layouts.cpp gui_test_support.cpp gui_test_support.h)
wb_add_gui_test(gui_layouts $<TARGET_FILE:test_gui_layouts> SCREEN 1920x1200)

# Issue 21's leftovers as a new user meets them: the camera kept over Apply, undo and layer changes; the
# first Apply after choosing a field; the dock that a click by the scroll bar floated; a scan framed on its
# principal axes; the drag sample's colours.
wb_gui_test_executable(test_gui_first_use test_first_use.cpp gui_test_support.cpp gui_test_support.h)
wb_add_gui_test(gui_first_use $<TARGET_FILE:test_gui_first_use>)

# The T-joint PDF report: the chart's legend lists every limit it draws; no heading ends a page (issue 21 item 10).
wb_gui_test_executable(test_gui_tjoint_pdf test_tjoint_pdf.cpp gui_test_support.cpp gui_test_support.h)
target_link_libraries(test_gui_tjoint_pdf PRIVATE weldbench_simulation)
wb_add_gui_test(gui_tjoint_pdf $<TARGET_FILE:test_gui_tjoint_pdf>)

# No label of a declaration names a paper ("paper", "seed 003"): the method's name, the citation in the help (issue 21 item 10).
wb_gui_test_executable(test_gui_labels test_labels.cpp)
target_link_libraries(test_gui_labels PRIVATE weldbench_simulation)
wb_add_gui_test(gui_labels $<TARGET_FILE:test_gui_labels>)

# Image regression tests: the main window's view directions and each tool page against
# tests/gui/baselines/*.png (refresh on purpose with tests/gui/update-baselines).
wb_gui_test_executable(test_gui_baselines test_baselines.cpp gui_test_support.cpp gui_test_support.h)
target_compile_definitions(test_gui_baselines PRIVATE WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
wb_add_gui_test(gui_baselines $<TARGET_FILE:test_gui_baselines>)
