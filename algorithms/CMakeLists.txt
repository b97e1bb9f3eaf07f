# The algorithms library: no Qt, no VTK (DESIGN §2).
# Each pipeline folder is its own static library so that a change in one
# recompiles and relinks only that part; weldbench_algorithms is their union.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(simulation)

# The point-cloud stages (filters, segmentation, features): one library, PCL
# templates kept to these few translation units.
add_library(weldbench_stages STATIC)
add_subdirectory(filters)
add_subdirectory(segmentation)
add_subdirectory(features)
target_link_libraries(weldbench_stages PUBLIC weldbench_core weldbench_geometry PRIVATE weldbench_warnings)
if(OpenMP_CXX_FOUND)
  target_link_libraries(weldbench_stages PRIVATE OpenMP::OpenMP_CXX)
endif()

add_subdirectory(recipe)
add_subdirectory(planning)
add_subdirectory(export)
add_subdirectory(inspection)
add_subdirectory(vision)

add_library(weldbench_algorithms INTERFACE)
target_link_libraries(weldbench_algorithms INTERFACE
  weldbench_core weldbench_geometry weldbench_io weldbench_stages weldbench_recipe weldbench_simulation
  weldbench_planning weldbench_export weldbench_inspection weldbench_vision)
