# Verilator build glue: mppi_verilate() turns Verilog into a static library holding the C++ model
# and the Verilator runtime, plus the header-only ModelHarness (model_harness.hpp).

find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
find_package(Threads REQUIRED)
set(verilator_FOUND ${verilator_FOUND} PARENT_SCOPE)  # so tests/ can skip without Verilator

set(MPPI_TRACE_DEPTH 99 CACHE STRING "Verilator --trace-depth and the harness's trace levels")

# mppi_verilate(TARGET t TOP module SOURCES v... [PREFIX Vname] [TRACE_FST] [THREADS n]
#               [X_UNIQUE] [VERILATOR_ARGS ...])
# Creates static library t (or adds to it when called again, so variants of one design share one
# runtime). Tracing is always compiled in: VCD by default, FST with TRACE_FST; the harness picks
# the matching class from MPPI_TRACE_FST. X_UNIQUE makes X assignments and uninitialised state
# random per +verilator+seed+N (run with +verilator+rand+reset+2), so two seeds expose X reliance.
function(mppi_verilate)
  cmake_parse_arguments(V "TRACE_FST;X_UNIQUE" "TARGET;TOP;PREFIX;THREADS"
                        "SOURCES;VERILATOR_ARGS" ${ARGN})
  # verilate() needs the package's variables, which live in the scope that found it.
  find_package(verilator QUIET HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
  if(NOT verilator_FOUND)
    message(FATAL_ERROR "mppi_verilate: Verilator not found (apt-get install verilator)")
  endif()
  if(NOT V_TARGET OR NOT V_TOP OR NOT V_SOURCES)
    message(FATAL_ERROR "mppi_verilate: TARGET, TOP and SOURCES are required")
  endif()
  if(NOT V_PREFIX)
    set(V_PREFIX V${V_TOP})
  endif()
  set(sources "")
  foreach(s ${V_SOURCES})
    get_filename_component(s "${s}" ABSOLUTE)
    list(APPEND sources "${s}")
  endforeach()

  set(args --trace-depth ${MPPI_TRACE_DEPTH} ${V_VERILATOR_ARGS})
  if(V_X_UNIQUE)
    list(APPEND args --x-assign unique --x-initial unique)
  endif()
  set(trace TRACE)
  set(fst 0)
  if(V_TRACE_FST)
    set(trace TRACE_FST)
    set(fst 1)
  endif()
  set(threads "")
  if(V_THREADS)
    set(threads THREADS ${V_THREADS})
  endif()

  if(NOT TARGET ${V_TARGET})
    add_library(${V_TARGET} STATIC)
    # Generated code is not ours to keep -Wextra clean.
    target_compile_options(${V_TARGET} PRIVATE -w)
    target_include_directories(${V_TARGET} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${V_TARGET} PUBLIC Threads::Threads)
    target_compile_definitions(${V_TARGET} PUBLIC MPPI_TRACE_FST=${fst}
                               MPPI_TRACE_DEPTH=${MPPI_TRACE_DEPTH})
    set_property(TARGET ${V_TARGET} PROPERTY MPPI_TRACE_FST ${fst})
  else()
    get_property(previous TARGET ${V_TARGET} PROPERTY MPPI_TRACE_FST)
    if(NOT previous STREQUAL fst)
      message(FATAL_ERROR "mppi_verilate: ${V_TARGET} mixes VCD and FST models")
    endif()
  endif()
  verilate(${V_TARGET} ${trace} ${threads} PREFIX ${V_PREFIX} TOP_MODULE ${V_TOP}
           SOURCES ${sources} VERILATOR_ARGS ${args})
  # The runtime's own include paths must reach users of the library too.
  target_include_directories(${V_TARGET} SYSTEM PUBLIC ${VERILATOR_ROOT}/include
                             ${VERILATOR_ROOT}/include/vltstd)
endfunction()

# --- The accelerator as run-time plugins (accel_model.hpp) ---------------------------------------
# Every build of mppi_accel (the generated ci and paper designs; with -DMPPI_RTL_DIR=DIR also the
# Verilog in DIR, design "external") becomes build/verilator/plugins/libmppi_accel_<design>.so,
# built by build_accel_plugin.sh at build time (the Verilog is generated at build time too), and
# loaded by the testbench (mppi regress, --controller rtl) with load_accel_model().
set(MPPI_RTL_DIR "" CACHE PATH "Also build the testbench's model from this directory of Verilog (top mppi_accel)")
option(MPPI_FST_PLUGINS "Also build each design's FST-tracing plugin (libmppi_accel_<design>_fst.so)" ON)
option(MPPI_RTL_COVERAGE "Also build the coverage plugin (Verilator --coverage: line, branch, toggle) of MPPI_COVERAGE_DESIGNS" ON)
set(MPPI_COVERAGE_DESIGNS "ci" CACHE STRING "Designs whose coverage plugin MPPI_RTL_COVERAGE builds (paper: ci/coverage.sh builds it on demand)")
set(MPPI_VERILATOR_THREADS 1 CACHE STRING "Verilator --threads of the accelerator plugins")
set(MPPI_VERILATOR_OPT "-O1" CACHE STRING "C++ optimisation of the Verilated accelerator plugins")
set(MPPI_ACCEL_PLUGIN_DIR ${CMAKE_BINARY_DIR}/verilator/plugins)
set(MPPI_ACCEL_PLUGIN_DIR ${MPPI_ACCEL_PLUGIN_DIR} PARENT_SCOPE)
set(_plugin_args --trace-depth ${MPPI_TRACE_DEPTH} --threads ${MPPI_VERILATOR_THREADS} --opt ${MPPI_VERILATOR_OPT} --quiet)
set(_plugin_deps ${CMAKE_CURRENT_SOURCE_DIR}/build_accel_plugin.sh ${CMAKE_CURRENT_SOURCE_DIR}/accel_plugin.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/accel_model.hpp ${CMAKE_CURRENT_SOURCE_DIR}/model_harness.hpp
    ${CMAKE_CURRENT_SOURCE_DIR}/trace_view.hpp)
set(_plugins "")
set(_designs "")
# Flavours of one design: "" (VCD traces), "_fst" (FST traces), "_cov" (coverage counters, VCD).
# The testbench picks the flavour from the trace file's extension and --coverage.
set(_flavours "")
if(MPPI_FST_PLUGINS)
  list(APPEND _flavours _fst)
endif()
# external first: with -DMPPI_RTL_DIR, "auto" (regress, --controller rtl) picks the foreign Verilog.
foreach(tag IN ITEMS external ci paper)
  if(tag STREQUAL "external")
    if(NOT MPPI_RTL_DIR)
      continue()
    endif()
    set(rtl ${MPPI_RTL_DIR})
    file(GLOB _ext_sources CONFIGURE_DEPENDS ${MPPI_RTL_DIR}/*.v ${MPPI_RTL_DIR}/*.sv)
    set(deps ${_ext_sources})
  else()
    set(rtl ${MPPI_RTL_ACCEL_DIR}/accel_${tag})
    # The generated files themselves, not rtl_accel's stamp: the generator rewrites only a file
    # whose text changed, so an rtl_gen edit that leaves the Verilog alone rebuilds no plugin.
    set(deps ${rtl}/mppi_accel.v ${rtl}/tail.v ${rtl}/tail_word.v ${rtl}/mppi_accel_${tag}_info.h)
    foreach(m IN LISTS MPPI_RTL_DATAPATHS)
      list(APPEND deps ${rtl}/${m}.v)
    endforeach()
  endif()
  # "vcd" stands for the plain flavour: a list holding only an empty string is an empty list, so
  # with -DMPPI_FST_PLUGINS=OFF and no coverage the loop would build no plugin at all.
  set(flavours vcd ${_flavours})
  if(MPPI_RTL_COVERAGE AND tag IN_LIST MPPI_COVERAGE_DESIGNS)
    list(APPEND flavours _cov)
  endif()
  foreach(flavour IN LISTS flavours)
    if(flavour STREQUAL "vcd")
      set(flavour "")
    endif()
    set(so ${MPPI_ACCEL_PLUGIN_DIR}/libmppi_accel_${tag}${flavour}.so)
    set(args ${_plugin_args})
    if(flavour STREQUAL "_fst")
      list(APPEND args --fst)
    elseif(flavour STREQUAL "_cov")
      list(APPEND args --coverage)
    endif()
    add_custom_command(
      OUTPUT ${so}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_accel_plugin.sh --rtl ${rtl} --out ${so} --design ${tag}
              --work ${MPPI_ACCEL_PLUGIN_DIR}/${tag}${flavour}.work ${args}
      DEPENDS ${deps} ${_plugin_deps}
      COMMENT "Verilating mppi_accel (${tag}${flavour}) into ${so}"
      VERBATIM)
    list(APPEND _plugins ${so})
  endforeach()
  list(APPEND _designs ${tag})
endforeach()
add_custom_target(accel_plugins ALL DEPENDS ${_plugins})
add_dependencies(accel_plugins rtl_accel)

add_library(mppi_accel_loader accel_loader.cpp)
target_include_directories(mppi_accel_loader PUBLIC ${PROJECT_SOURCE_DIR})
list(JOIN _designs "," _designs_text)
target_compile_definitions(mppi_accel_loader PRIVATE MPPI_ACCEL_PLUGIN_DIR="${MPPI_ACCEL_PLUGIN_DIR}"
                           MPPI_ACCEL_DESIGNS="${_designs_text}")
target_link_libraries(mppi_accel_loader PUBLIC ${CMAKE_DL_LIBS})
# Whoever loads a model needs the plugins built.
add_dependencies(mppi_accel_loader accel_plugins)
