# The geometry module (algorithms/geometry): each model's minimal sample,
# distance and refit on hand-computed cases, and the RANSAC engine on
# synthetic data whose inliers are known.
wb_unit_test(test_geometry
  SOURCES test_models.cpp test_ransac.cpp
  LIBS weldbench_geometry)
