# The tool pages, one folder each, and the robot program export dialog: the
# workflows that need calibration and planning code, kept out of
# weldbench_widgets (which holds only what every page draws with).
add_library(weldbench_tools STATIC
  # Hand-eye calibration (issue 4).
  handeye/handeye_page.cpp
  handeye/handeye_page.h
  # Robot programs from a plan (issue 7).
  export/export_dialog.cpp
  export/export_dialog.h
  # Weld path planning: the mesh planner or a plan file, drawn over the scan (issue 7).
  planning/planning_page.cpp
  planning/planning_page.h
  # The weld seam in a camera image: the segmentation network, its skeleton, the 3-D seam (issue 19).
  segment/segment_page.cpp
  segment/segment_page.h
  # The mono + depth seam of a camera frame: edges and chains with live preview, the 3-D seam (issue 15 item 8).
  seam/seam_page.cpp
  seam/seam_page.h
  # A camera frame or stereo pair beside the 3-D view, linked to it (issue 14 item 5); the frame's file fields.
  frame/frame_dock.cpp
  frame/frame_dock.h
  frame/frame_files.cpp
  frame/frame_files.h
  frame/frame_file_rows.cpp
  frame/frame_file_rows.h
  frame/frame_image.cpp
  frame/frame_image.h
  frame/frame_view.cpp
  frame/frame_view.h
  # The cone-block user frame (issue 5).
  ucs/ucs_page.cpp
  ucs/ucs_page.h
  # T-joint inspection, with the drawing and the PDF report it shares (issue 6).
  inspection/inspection_page.cpp
  inspection/inspection_page.h
  inspection/tjoint_drawing.cpp
  inspection/tjoint_drawing.h
  inspection/tjoint_pdf.cpp
  inspection/tjoint_pdf.h
  # Production records: control charts of a results database (issue 22).
  production/production_page.cpp
  production/production_page.h
)
set_target_properties(weldbench_tools PROPERTIES AUTOMOC ON)
target_link_libraries(weldbench_tools
  PUBLIC weldbench_widgets weldbench_calibration weldbench_production
  PRIVATE weldbench_warnings)
