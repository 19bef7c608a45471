# rtl_gen/: the compiler from the hls kernel to Verilog. One dataflow IR from trace to Verilog;
# this library holds the tracer, the IR, its passes, interpreter and text dump, the scheduler and
# the Verilog emitter. Reads hls/ only.
add_library(mppi_rtl_gen
  ir/ir.cpp
  ir/formats.cpp
  ir/interpreter.cpp
  ir/dump.cpp
  ir/node_plan.cpp
  trace/trace_scope.cpp
  trace/sym.cpp
  trace/sym_scopes.cpp
  trace/datapaths.cpp
  passes/rewrite.cpp
  passes/pass_fold.cpp
  passes/pass_simplify.cpp
  passes/pass_ranges.cpp
  passes/pass_cse.cpp
  passes/pass_dce.cpp
  passes/pass_strength.cpp
  passes/passes.cpp
  passes/split_multiplies.cpp
  passes/split_resizes.cpp
  passes/compare_by_difference.cpp
  passes/fuse_add_subtract.cpp
  schedule/delay_model.cpp
  schedule/schedule.cpp
  schedule/schedule_dump.cpp
  schedule/latency_model.cpp
  ir/bit_demand.cpp
  ir/value_ranges.cpp
  codegen/vast.cpp
  codegen/verilog_text.cpp
  codegen/verilog_emitter.cpp
  codegen/verilator_ports.cpp
  codegen/emit_datapaths.cpp
  codegen/accel_layout.cpp
  codegen/accel_blocks.cpp
  codegen/accel_ports.cpp
  codegen/accel_load.cpp
  codegen/accel_rollout.cpp
  codegen/accel_lanes.cpp
  codegen/accel_minimum.cpp
  codegen/accel_weighting.cpp
  codegen/accel_tail.cpp
  codegen/accel_checks.cpp
  codegen/accel_fsm.cpp
  codegen/accelerator.cpp
)
target_include_directories(mppi_rtl_gen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_rtl_gen PUBLIC mppi_hls mppi_common PRIVATE nlohmann_json::nlohmann_json)

add_executable(mppi-rtl-gen-datapaths rtl_gen_main.cpp)
target_link_libraries(mppi-rtl-gen-datapaths PRIVATE mppi_rtl_gen CLI11::CLI11)

# The generated modules live in the build tree only: the design at 5 ns in rtl/datapaths, and
# for the tests the same at 4 ns (deeper pipelines) in rtl/datapaths_4ns. The
# tool rewrites a file only when its content changes, so a stamp tells make that the step ran.
set(MPPI_RTL_DATAPATHS noise rollout weight seed)
set(MPPI_DATAPATHS_DIR ${CMAKE_BINARY_DIR}/rtl/datapaths)
set(MPPI_DATAPATHS_DIR_4NS ${CMAKE_BINARY_DIR}/rtl/datapaths_4ns)
# mppi_rtl_datapaths(DIR PERIOD SUFFIX): the generator's files at one clock period, SUFFIX naming
# the port headers' model classes (--model-suffix); the stamp goes to _rtl_stamps.
function(mppi_rtl_datapaths dir period suffix)
  set(files ${dir}/schedule.txt ${dir}/schedule.json)
  foreach(m IN LISTS MPPI_RTL_DATAPATHS)
    list(APPEND files ${dir}/${m}.v ${dir}/${m}${suffix}_ports.h)
  endforeach()
  set(suffix_arg "")
  if(suffix)
    set(suffix_arg --model-suffix ${suffix})
  endif()
  add_custom_command(
    OUTPUT ${dir}/generated.stamp
    BYPRODUCTS ${files}
    COMMAND mppi-rtl-gen-datapaths --out ${dir} --period ${period} ${suffix_arg}
    COMMAND ${CMAKE_COMMAND} -E touch ${dir}/generated.stamp
    DEPENDS mppi-rtl-gen-datapaths
    COMMENT "Generating the datapath modules at ${period} ns in ${dir}"
    VERBATIM)
  set(_rtl_stamps ${_rtl_stamps} ${dir}/generated.stamp PARENT_SCOPE)
endfunction()
set(_rtl_stamps "")
mppi_rtl_datapaths(${MPPI_DATAPATHS_DIR} 5.0 "")
mppi_rtl_datapaths(${MPPI_DATAPATHS_DIR_4NS} 4.0 _4ns)
add_custom_target(rtl_datapaths ALL DEPENDS ${_rtl_stamps})

# The top level mppi_accel (accelerator.hpp) with its modules, at 5 ns: rtl/accel_ci (K = 64,
# N = 8, P = 2, the ci profile's sizes) and rtl/accel_paper (K = 512, N = 16, P = 4); other
# kernel parameters are hls::KernelParams' defaults. Suffix _ci / _paper names the info header.
# rtl/accel_odd (K = 60, N = 8, P = 4: K/P = 15 odd, so one weighting reader per lane) is only
# linted (tests/): the other designs have two.
set(MPPI_RTL_ACCEL_DIR ${CMAKE_BINARY_DIR}/rtl)
set(_accel_stamps "")
foreach(cfg IN ITEMS "ci;64;8;2" "paper;512;16;4" "odd;60;8;4")
  list(GET cfg 0 tag)
  list(GET cfg 1 k)
  list(GET cfg 2 n)
  list(GET cfg 3 p)
  set(dir ${MPPI_RTL_ACCEL_DIR}/accel_${tag})
  add_custom_command(
    OUTPUT ${dir}/generated.stamp
    BYPRODUCTS ${dir}/mppi_accel.v ${dir}/tail.v ${dir}/mppi_accel_${tag}_info.h
    COMMAND mppi-rtl-gen-datapaths --out ${dir} --period 5.0 --accel --K ${k} --N ${n} --P ${p} --model-suffix _${tag}
    COMMAND ${CMAKE_COMMAND} -E touch ${dir}/generated.stamp
    DEPENDS mppi-rtl-gen-datapaths
    COMMENT "Generating mppi_accel (K=${k}, N=${n}, P=${p}) in ${dir}"
    VERBATIM)
  list(APPEND _accel_stamps ${dir}/generated.stamp)
endforeach()
add_custom_target(rtl_accel ALL DEPENDS ${_accel_stamps})
set(MPPI_RTL_ACCEL_DIR ${MPPI_RTL_ACCEL_DIR} PARENT_SCOPE)
set(MPPI_RTL_DATAPATHS ${MPPI_RTL_DATAPATHS} PARENT_SCOPE)
set(MPPI_DATAPATHS_DIR ${MPPI_DATAPATHS_DIR} PARENT_SCOPE)
set(MPPI_DATAPATHS_DIR_4NS ${MPPI_DATAPATHS_DIR_4NS} PARENT_SCOPE)
