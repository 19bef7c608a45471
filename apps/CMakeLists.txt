# The bridge from golden transactions and parameters to the fixed-point kernel.
add_library(mppi_csim csim/csim_controller.cpp csim/csim_accuracy.cpp)
target_include_directories(mppi_csim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_csim PUBLIC mppi_golden mppi_vectors mppi_hls)

# The MPPI testbench: uvm_lite's roles around the accelerator plugin (verilator/accel_model.hpp),
# checked against the C simulation and golden.
add_library(mppi_testbench
  testbench/accel_transaction.cpp
  testbench/golden_check.cpp
  testbench/mppi_coverage.cpp
  testbench/accel_environment.cpp
  testbench/accel_monitor.cpp
  testbench/regression.cpp
  testbench/regression_pool.cpp
  testbench/regression_report.cpp
  testbench/regression_html.cpp
  testbench/test_setup.cpp
  testbench/rtl_controller.cpp
  testbench/random_transactions.cpp
  testbench/noise_corners.cpp
  testbench/directed_transactions.cpp
)
target_include_directories(mppi_testbench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_testbench PUBLIC mppi_csim mppi_uvm_lite mppi_accel_loader OpenMP::OpenMP_CXX Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json mppi_common)
# The SAIF header's VERSION (mppi regress --saif).
target_compile_definitions(mppi_testbench PRIVATE MPPI_VERSION="${PROJECT_VERSION}")

# The `mppi` command-line program: one executable, one file per subcommand.
add_executable(mppi
  main.cpp
  common_options.cpp
  run_support.cpp
  cmd_track_gen.cpp
  cmd_closed_loop.cpp
  cmd_experiment.cpp
  cmd_record.cpp
  cmd_directed.cpp
  cmd_bench.cpp
  cmd_precision.cpp
  cmd_csim_check.cpp
  cmd_rtl_gen.cpp
  cmd_regress.cpp
  cmd_coverage_merge.cpp
  cmd_mutate.cpp
  cmd_rtl_bench.cpp
)
target_link_libraries(mppi PRIVATE mppi_testbench mppi_golden mppi_vectors mppi_csim mppi_rtl_gen mppi_mutation CLI11::CLI11 nlohmann_json::nlohmann_json)
# Where the program writes by default (mppi record): the build tree, never the sources.
target_compile_definitions(mppi PRIVATE MPPI_BINARY_DIR="${CMAKE_BINARY_DIR}")
