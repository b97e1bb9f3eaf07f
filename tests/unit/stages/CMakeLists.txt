wb_unit_test(test_stages
  SOURCES test_filters.cpp test_features.cpp test_grid_neighbours.cpp test_segmentation.cpp test_ransac_shapes.cpp
    test_stage_recipes.cpp test_segmentation_pcl.cpp test_neighbour_stages_pcl.cpp
  LIBS weldbench_stages weldbench_recipe weldbench_simulation)
