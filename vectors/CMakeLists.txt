# vectors/: the recorded transaction format (reader, writer). Depends on golden/ for the types.
add_library(mppi_vectors transaction_file.cpp)
target_include_directories(mppi_vectors PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_vectors PUBLIC mppi_golden)
target_compile_definitions(mppi_vectors PUBLIC MPPI_VECTORS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
