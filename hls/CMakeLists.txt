# hls/: the bit-accurate fixed-point kernel (number type, operations, math functions, kernel).
# Depends on nothing else in the repository. One source per line, so the list is easy to extend.
add_library(mppi_hls
  fixed.cpp
  number_ops.cpp
  kernel.cpp
)
target_include_directories(mppi_hls PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_hls PUBLIC OpenMP::OpenMP_CXX)
