# objik_ik: the method (SPEC §3-§8). GLM and Eigen only; never MuJoCo.
add_library(objik_ik
  src/primitive.cc
)
target_include_directories(objik_ik PUBLIC include)
target_link_libraries(objik_ik PUBLIC glm::glm Eigen3::Eigen)
