# golden/: the double-precision reference MPPI (Eigen + OpenMP). Depends on nothing else here.
add_library(mppi_golden
  params.cpp
  noise.cpp
  filters.cpp
  mppi_solver.cpp
  reference.cpp
  track.cpp
  track_gen.cpp
  closed_loop.cpp
  experiment.cpp
  svg_plot.cpp
)
target_include_directories(mppi_golden PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_golden PUBLIC mppi_common Eigen3::Eigen OpenMP::OpenMP_CXX)
