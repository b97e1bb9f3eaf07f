target_sources(weldbench_stages PRIVATE
  cluster_labels.cpp
  ransac_params.cpp
  ransac_plane_stage.cpp
  ransac_shape_stage.cpp
  euclidean_clusters_stage.cpp
  region_growing_stage.cpp
)
