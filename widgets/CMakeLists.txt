# The widgets library: the VTK cloud view, parameter panels, histograms and
# the job runner every page uses. Qt and VTK are found here, not
# at the top level, so that the core libraries never see them (DESIGN §2).
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  FiltersSources
  RenderingCore
  RenderingOpenGL2
  RenderingAnnotation
  RenderingFreeType
  InteractionStyle
  InteractionWidgets
  GUISupportQt)

# Folders by role: view/ (the 3-D view and what is drawn in it), params/
# (panels built from parameter declarations), charts/ (histogram, colour bar,
# tables); job_runner and message_label serve every page. The tool pages live
# in app/gui/tools/, so this library needs no calibration code (the top-level
# CMakeLists.txt fails the configure step if it links it).
add_library(weldbench_widgets STATIC
  view/cloud_colours.cpp
  view/cloud_colours.h
  view/cloud_overlay.cpp
  view/cloud_overlay.h
  view/cloud_overlay_vtk.h
  view/cloud_view.cpp
  view/cloud_view.h
  view/crop_box_widget.cpp
  view/crop_box_widget.h
  view/image_overlay_view.cpp
  view/image_overlay_view.h
  view/model_overlay.cpp
  view/model_overlay.h
  params/stage_panel.cpp
  params/stage_panel.h
  params/stage_presets.cpp
  params/stage_presets.h
  charts/histogram_widget.cpp
  charts/histogram_widget.h
  charts/colour_bar.cpp
  charts/colour_bar.h
  charts/cluster_table.cpp
  charts/cluster_table.h
  charts/groove_section_view.cpp
  charts/groove_section_view.h
  charts/series_chart.cpp
  charts/series_chart.h
  charts/control_chart.cpp
  charts/control_chart.h
  message_label.cpp
  panel_scroll_area.cpp
  panel_scroll_area.h
  message_label.h
  job_runner.cpp
  retranslate.cpp
  retranslate.h
  decimal_spin_box.h
  job_runner.h
  number_text.h
  save_path.cpp
  save_path.h
)
set_target_properties(weldbench_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(weldbench_widgets
  PUBLIC weldbench_algorithms Qt5::Core Qt5::Gui Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE weldbench_warnings)
# Registers VTK's object factories (OpenGL2 render window, FreeType text, ...)
# in the translation units of this library that include VTK headers.
vtk_module_autoinit(TARGETS weldbench_widgets MODULES ${VTK_LIBRARIES})
