# The widgets library: the VTK cloud view and (later) parameter panels,
# histograms, calibration and inspection pages. Qt and VTK are found here, not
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

add_library(weldbench_widgets STATIC
  cloud_colours.cpp
  cloud_colours.h
  cloud_overlay.cpp
  cloud_overlay.h
  cloud_overlay_vtk.h
  cloud_view.cpp
  cloud_view.h
  histogram_widget.cpp
  histogram_widget.h
  stage_panel.cpp
  stage_panel.h
  colour_bar.cpp
  colour_bar.h
  cluster_table.cpp
  cluster_table.h
  model_overlay.cpp
  model_overlay.h
  stage_presets.cpp
  stage_presets.h
  crop_box_widget.cpp
  crop_box_widget.h
  message_label.cpp
  message_label.h
  job_runner.cpp
  job_runner.h
)
set_target_properties(weldbench_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(weldbench_widgets
  PUBLIC weldbench_algorithms Qt5::Core Qt5::Gui Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE weldbench_warnings)
# Registers VTK's object factories (OpenGL2 render window, FreeType text, ...)
# in the translation units of this library that include VTK headers.
vtk_module_autoinit(TARGETS weldbench_widgets MODULES ${VTK_LIBRARIES})

# The hand-eye calibration page (issue 4): a self-contained QWidget.
target_sources(weldbench_widgets PRIVATE handeye_page.cpp handeye_page.h export_dialog.cpp export_dialog.h)
target_link_libraries(weldbench_widgets PUBLIC weldbench_calibration)
# The weld path planning page (issue 7): the mesh planner or a plan file, drawn over the scan.
target_sources(weldbench_widgets PRIVATE planning_page.cpp planning_page.h)

# The cone-block user-frame (UCS) page (issue 5): a self-contained QWidget.
target_sources(weldbench_widgets PRIVATE ucs_page.cpp ucs_page.h)

# The T-joint inspection page (issue 6), and the drawing and PDF report it shares.
target_sources(weldbench_widgets PRIVATE inspection_page.cpp inspection_page.h tjoint_drawing.cpp tjoint_drawing.h
  tjoint_pdf.cpp tjoint_pdf.h)
