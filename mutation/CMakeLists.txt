# mutation/: fault injection for the regression (mutation.hpp): mutants of a generated design
# directory, for ci/mutation.sh and `mppi mutate`. Reads the generated Verilog and rebuilds the
# generator's trees of it (rtl_gen/codegen/).
add_library(mppi_mutation STATIC
  mutation.cpp
  mutation_sites.cpp
  mutation_datapath.cpp
  mutation_top.cpp
  mutation_top_control.cpp
)
target_include_directories(mppi_mutation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_mutation PUBLIC mppi_rtl_gen mppi_common)
