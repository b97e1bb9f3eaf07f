# The weldbench GUI. Everything but main() is in weldbench_gui so that the GUI
# tests (tests/gui) drive the same MainWindow as the application.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets)

# The papers' recipes (resources/presets/*.json) as Qt resources under
# :/presets, for the Presets menu: found wherever the executable is. The .qrc
# is generated so that a new preset file needs no edit here.
file(GLOB WB_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
set(WB_PRESET_QRC "<RCC>\n  <qresource prefix=\"/presets\">\n")
foreach(preset ${WB_PRESET_FILES})
  get_filename_component(preset_name ${preset} NAME)
  string(APPEND WB_PRESET_QRC "    <file alias=\"${preset_name}\">${preset}</file>\n")
endforeach()
string(APPEND WB_PRESET_QRC "  </qresource>\n</RCC>\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/presets.qrc CONTENT "${WB_PRESET_QRC}" @ONLY)
qt5_add_resources(WB_PRESET_RESOURCES ${CMAKE_CURRENT_BINARY_DIR}/presets.qrc)

add_subdirectory(tools)

add_library(weldbench_gui STATIC
  cloud_loader.cpp
  cloud_loader.h
  document.cpp
  document.h
  gui_setup.cpp
  gui_setup.h
  language.cpp
  language.h
  layer_commands.cpp
  layer_commands.h
  layer_tree.cpp
  layer_tree.h
  main_window.cpp
  main_window.h
  main_window_frame.cpp
  session.cpp
  session.h
  workbench.cpp
  workbench.h
  ${WB_PRESET_RESOURCES}
)
set_target_properties(weldbench_gui PROPERTIES AUTOMOC ON)
target_link_libraries(weldbench_gui
  PUBLIC weldbench_tools weldbench_widgets weldbench_algorithms weldbench_translations Qt5::Widgets
  PRIVATE weldbench_warnings)
target_compile_definitions(weldbench_gui PRIVATE
  WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WB_VERSION="${PROJECT_VERSION}")

add_executable(weldbench main.cpp)
target_link_libraries(weldbench PRIVATE weldbench_gui weldbench_warnings)

install(TARGETS weldbench RUNTIME DESTINATION bin)
# Help > Quick start opens the README from share/doc/weldbench (findReadme).
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/weldbench)
# The sample scans go to share/weldbench/samples, where findSampleScan looks.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/samples/ DESTINATION share/weldbench/samples
  FILES_MATCHING PATTERN "*.pcd" PATTERN "*.ply")
