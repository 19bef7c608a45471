# uvm_lite: the generic testbench library (UVM's roles, the Vitis protocol agents, reports).
# No Verilator dependency: agents are templates over bus adapters.
add_library(mppi_uvm_lite STATIC
  cosim_report.cpp
  coverage.cpp
  csv.cpp
  junit.cpp
  environment.cpp
  report_server.cpp
  scoreboard.cpp
  sequence_item.cpp
  test.cpp)
target_include_directories(mppi_uvm_lite PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_uvm_lite PUBLIC mppi_common PRIVATE nlohmann_json::nlohmann_json)
