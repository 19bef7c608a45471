include(GoogleTest)

# Scratch directories for every test binary: removed when a test passes, kept when it fails.
add_library(mppi_test_support STATIC common/scratch_dir.cpp)
target_include_directories(mppi_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_test_support PUBLIC GTest::gtest)

# mppi_test(NAME SOURCES... LIBS ...): one GoogleTest executable, its cases registered with ctest.
function(mppi_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} mppi_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MPPI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

mppi_test(test_track SOURCES test_track.cpp LIBS mppi_golden)
mppi_test(test_noise SOURCES test_noise.cpp LIBS mppi_golden)
mppi_test(test_dynamics SOURCES test_dynamics.cpp LIBS mppi_golden)
mppi_test(test_filters SOURCES test_filters.cpp LIBS mppi_golden)
mppi_test(test_params SOURCES test_params.cpp LIBS mppi_golden)
mppi_test(test_solver SOURCES test_solver.cpp LIBS mppi_golden)
mppi_test(test_vectors SOURCES test_vectors.cpp LIBS mppi_vectors)
mppi_test(test_closed_loop SOURCES test_closed_loop.cpp LIBS mppi_golden)
mppi_test(test_recorded_vectors SOURCES test_recorded_vectors.cpp LIBS mppi_vectors)
mppi_test(test_kernel SOURCES test_kernel.cpp LIBS mppi_csim mppi_vectors)
mppi_test(test_fixed SOURCES test_fixed.cpp LIBS mppi_hls)
mppi_test(test_math_functions SOURCES test_math_functions.cpp LIBS mppi_hls)
mppi_test(test_rtl_ir SOURCES test_rtl_ir.cpp LIBS mppi_rtl_gen)
mppi_test(test_rtl_value_ranges SOURCES test_rtl_value_ranges.cpp LIBS mppi_rtl_gen)

# uvm_lite on the tiny DUT: the correct design (BUG 0) and its broken variants in one library,
# sharing one Verilator runtime.
if(verilator_FOUND)
  foreach(bug IN ITEMS 0 1 2 3 4)
    mppi_verilate(TARGET tiny_adder_models TOP tiny_adder PREFIX Vtiny_adder_bug${bug} X_UNIQUE
                  SOURCES rtl/tiny_adder.v VERILATOR_ARGS -GBUG=${bug})
  endforeach()
  mppi_test(test_uvm_lite SOURCES test_uvm_lite.cpp
            LIBS mppi_uvm_lite tiny_adder_models nlohmann_json::nlohmann_json)
endif()

# The tiny DUT's lint: any output at all (a warning) fails, for every variant.
find_program(MPPI_VERILATOR verilator)
find_program(MPPI_IVERILOG iverilog)
set(silent sh -c [[out=$("$0" "$@" 2>&1) && [ -z "$out" ] || (printf '%s\n' "$out" && exit 1)]])
foreach(bug IN ITEMS 0 1 2 3 4)
  if(MPPI_VERILATOR)
    add_test(NAME lint_tiny_adder_verilator_bug${bug}
             COMMAND ${silent} ${MPPI_VERILATOR} --lint-only -Wall -GBUG=${bug}
                     ${CMAKE_CURRENT_SOURCE_DIR}/rtl/tiny_adder.v)
  endif()
  if(MPPI_IVERILOG)
    add_test(NAME lint_tiny_adder_iverilog_bug${bug}
             COMMAND ${silent} ${MPPI_IVERILOG} -g2012 -Wall -Ptiny_adder.BUG=${bug} -o /dev/null
                     ${CMAKE_CURRENT_SOURCE_DIR}/rtl/tiny_adder.v)
  endif()
endforeach()

# rtl_gen's scheduler and the generated datapath modules (written by rtl_gen/CMakeLists.txt into
# MPPI_DATAPATHS_DIR in the build tree): schedules; lint where any output at all fails the test;
# the Verilated modules against the C simulation.
mppi_test(test_rtl_schedule SOURCES test_rtl_schedule.cpp LIBS mppi_rtl_gen)
# The Verilog syntax tree (rtl_gen/codegen/vast.hpp) and the emitter's text of a hand-built graph.
mppi_test(test_rtl_vast SOURCES test_rtl_vast.cpp LIBS mppi_rtl_gen)

find_program(MPPI_VERILATOR_EXE verilator)
find_program(MPPI_IVERILOG_EXE iverilog)
# Hand-built graphs' emitted Verilog simulated by Icarus against the interpreter.
if(MPPI_IVERILOG_EXE)
  mppi_test(test_rtl_icarus SOURCES test_rtl_icarus.cpp LIBS mppi_rtl_gen)
  target_compile_definitions(test_rtl_icarus PRIVATE MPPI_IVERILOG_EXE="${MPPI_IVERILOG_EXE}")
endif()
# mppi_rtl_lint(NAME TOP SOURCES...): lint with Verilator (-Wall) and Icarus (-Wall); any output
# at all fails the test (run_clean.cmake).
function(mppi_rtl_lint name top)
  string(REPLACE ";" "|" srcs "${ARGN}")
  if(MPPI_VERILATOR_EXE)
    add_test(NAME rtl_lint_verilator_${name}
             COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${MPPI_VERILATOR_EXE}|--lint-only|-Wall|--top-module|${top}|${srcs}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_clean.cmake)
  endif()
  if(MPPI_IVERILOG_EXE)
    add_test(NAME rtl_lint_iverilog_${name}
             COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${MPPI_IVERILOG_EXE}|-g2012|-Wall|-o|/dev/null|${srcs}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_clean.cmake)
  endif()
endfunction()
foreach(m IN LISTS MPPI_RTL_DATAPATHS)
  mppi_rtl_lint(${m} ${m} ${MPPI_DATAPATHS_DIR}/${m}.v)
  mppi_rtl_lint(${m}_4ns ${m} ${MPPI_DATAPATHS_DIR_4NS}/${m}.v)
endforeach()

# Open static timing (ci/synth/sta.sh: Yosys synth_xilinx xc7 + sta): a module as generated for
# the 5 ns design meets 5 ns. Here the two that synthesise in a minute or two (seed, weight); all
# of them and the tail in the nightly (ci/synth.sh --timing --check: noise and rollout take 5 to
# 20 minutes each on this machine).
find_program(MPPI_YOSYS_EXE yosys)
if(MPPI_YOSYS_EXE)
  foreach(m IN ITEMS seed weight)
    add_test(NAME Timing.${m}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/timing/meets_period.sh ${PROJECT_SOURCE_DIR}
                     ${MPPI_DATAPATHS_DIR}/${m}.v 5 ${CMAKE_CURRENT_BINARY_DIR}/timing/${m})
    set_tests_properties(Timing.${m} PROPERTIES LABELS timing TIMEOUT 1200)
  endforeach()
endif()

# verilate() runs Verilator at configure time, so the Verilated test is a project of its own
# (rtl_datapaths/), configured and built after the generator has written the modules.
if(MPPI_VERILATOR_EXE)
  include(ExternalProject)
  ExternalProject_Add(rtl_datapaths_verilated
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/rtl_datapaths
    BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/rtl_datapaths
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
               -DMPPI_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DMPPI_DATAPATHS_DIR=${MPPI_DATAPATHS_DIR}
               -DMPPI_DATAPATHS_DIR_4NS=${MPPI_DATAPATHS_DIR_4NS}
               -DMPPI_RTL_GEN_LIB=$<TARGET_FILE:mppi_rtl_gen> -DMPPI_HLS_LIB=$<TARGET_FILE:mppi_hls>
               -DMPPI_COMMON_LIB=$<TARGET_FILE:mppi_common>
               -DMPPI_SANITIZE=${MPPI_SANITIZE}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    DEPENDS rtl_datapaths mppi_rtl_gen mppi_hls mppi_common)
  foreach(suite IN ITEMS RtlDatapaths RtlDatapaths4ns)
    foreach(m IN ITEMS Noise Rollout Weight Seed)
      add_test(NAME ${suite}.${m}
               COMMAND ${CMAKE_CURRENT_BINARY_DIR}/rtl_datapaths/test_rtl_datapaths --gtest_filter=${suite}.${m})
    endforeach()
  endforeach()
else()
  message(STATUS "verilator not found: the generated datapath modules are not lint-checked nor simulated")
endif()

# The top level mppi_accel (rtl_gen/codegen/accelerator.hpp, written into MPPI_RTL_ACCEL_DIR by the
# target rtl_accel): lint with both tools (any output fails), and the Verilated module against
# the C simulation (test_rtl_accel, on the plugins of verilator/).
foreach(tag IN ITEMS ci paper odd)
  set(d ${MPPI_RTL_ACCEL_DIR}/accel_${tag})
  mppi_rtl_lint(mppi_accel_${tag} mppi_accel ${d}/mppi_accel.v ${d}/seed.v ${d}/noise.v ${d}/rollout.v ${d}/weight.v ${d}/tail.v ${d}/tail_word.v)
endforeach()
# The Verilated accelerator (verilator/ plugins) against the C simulation: a hand-written driver
# (test_rtl_accel) and the MPPI testbench on uvm_lite (test_testbench: the regression on subsets
# at ci and paper, X seeds, reset in the middle of a transaction, back-to-back and gapped starts,
# traces).
if(verilator_FOUND)
  mppi_test(test_rtl_accel SOURCES test_rtl_accel.cpp LIBS mppi_csim mppi_accel_loader)
  mppi_test(test_testbench SOURCES test_testbench.cpp LIBS mppi_testbench)
  # The command line end to end: every recorded transaction at paper (about 15 s on 2 cores), and
  # the RTL in the closed loop for one lap at paper (1346 steps, each checked bit-exact against the
  # C simulation by the controller's scoreboard; about 30 s).
  add_test(NAME Regress.PaperAllRecorded
           COMMAND mppi regress --jobs 2 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/regress_paper)
  set_tests_properties(Regress.PaperAllRecorded PROPERTIES PROCESSORS 2)
  add_test(NAME Regress.PaperRandom
           COMMAND mppi regress --tests none --random 10 --random-seed 101 --jobs 2 --quiet
                   --out ${CMAKE_CURRENT_BINARY_DIR}/regress_random)
  set_tests_properties(Regress.PaperRandom PROPERTIES PROCESSORS 2)
  add_test(NAME Regress.CiRecorded
           COMMAND mppi regress --vectors ${PROJECT_SOURCE_DIR}/vectors/transactions_ci --quiet
                   --out ${CMAKE_CURRENT_BINARY_DIR}/regress_ci)
  # The daily uses (issue 11): waveforms in real time with a GTKWave view, schema-valid JUnit and
  # RFC 4180 CSV, RTL code and functional coverage, the command line's errors and selection
  # (tests/reports/*.sh, each on the ci design, seconds each).
  set(_reports ${CMAKE_CURRENT_SOURCE_DIR}/reports)
  set(_ci_vectors ${PROJECT_SOURCE_DIR}/vectors/transactions_ci)
  add_test(NAME Reports.TraceRealTimeAndView
           COMMAND ${_reports}/trace_check.sh $<TARGET_FILE:mppi> ${_ci_vectors} ${CMAKE_CURRENT_BINARY_DIR}/trace_check)
  add_test(NAME Reports.JUnitCsvJsonl
           COMMAND ${_reports}/reports_check.sh $<TARGET_FILE:mppi> ${_ci_vectors} ${CMAKE_CURRENT_SOURCE_DIR}/junit/junit.xsd
                   ${CMAKE_CURRENT_BINARY_DIR}/reports_check)
  add_test(NAME Reports.CliErrorsAndSelection
           COMMAND ${_reports}/cli_check.sh $<TARGET_FILE:mppi> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_check)
  add_test(NAME Reports.Hygiene COMMAND ${_reports}/hygiene_check.sh $<TARGET_FILE:mppi> ${PROJECT_SOURCE_DIR})
  find_program(MPPI_CHROMIUM NAMES chromium chromium-browser)
  if(MPPI_CHROMIUM)
    add_test(NAME Reports.IndexHtmlRenders
             COMMAND ${_reports}/html_check.sh $<TARGET_FILE:mppi> ${_ci_vectors} ${CMAKE_CURRENT_BINARY_DIR}/html_check)
  else()
    message(STATUS "chromium not found: Reports.IndexHtmlRenders is not registered (apt-get install chromium)")
  endif()
  if(MPPI_RTL_COVERAGE AND "ci" IN_LIST MPPI_COVERAGE_DESIGNS)
    add_test(NAME Reports.Coverage
             COMMAND ${_reports}/coverage_check.sh $<TARGET_FILE:mppi> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/coverage_check)
  endif()
  add_test(NAME ClosedLoop.RtlInTheLoop
           COMMAND mppi closed-loop --track ${PROJECT_SOURCE_DIR}/vectors/tracks/track1.csv --controller rtl)
  set_tests_properties(ClosedLoop.RtlInTheLoop PROPERTIES PASS_REGULAR_EXPRESSION "\\(rtl\\): success")
endif()
mppi_test(test_latency_model SOURCES test_latency_model.cpp LIBS mppi_rtl_gen)
include(bad_input.cmake)
include(mutation.cmake)
# The quick formal property (formal/control.py, issue 13 item 5): vld_with_done on the ci design
# by k-induction, and refuted on a mutant (tests/formal/quick_property.sh, ~30 s). The rest of
# formal/ (ci/formal.sh: every control property to depth kCycles + 2, the equivalence proofs)
# runs in the nightly.
find_program(MPPI_FORMAL_YOSYS yosys)
find_program(MPPI_FORMAL_PYTHON3 python3)
if(MPPI_FORMAL_YOSYS AND MPPI_FORMAL_PYTHON3)
  add_test(NAME Formal.VldWithDone
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/formal/quick_property.sh $<TARGET_FILE:mppi> ${MPPI_RTL_ACCEL_DIR}/accel_ci
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/formal_quick)
  set_tests_properties(Formal.VldWithDone PROPERTIES TIMEOUT 300)
  # formal/u1_sweep.py's structure check (it can fail) and its check of the directed table; the
  # sweep of every U1 itself is nightly.
  add_test(NAME Formal.U1SweepChecks
           COMMAND ${MPPI_FORMAL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/formal/u1_sweep_checks.py $<TARGET_FILE:mppi>
                   ${MPPI_RTL_ACCEL_DIR}/accel_ci ${CMAKE_CURRENT_BINARY_DIR}/formal_u1_sweep)
  set_tests_properties(Formal.U1SweepChecks PROPERTIES TIMEOUT 300)
  # formal/cut_sweep.py on one mutant with three cuts: proven, a difference found, the structure
  # check failing (the paper design's sweeps are nightly, ci/formal.sh).
  add_test(NAME Formal.CutSweepChecks
           COMMAND ${MPPI_FORMAL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/formal/cut_sweep_checks.py $<TARGET_FILE:mppi>
                   ${MPPI_RTL_ACCEL_DIR}/accel_ci ${CMAKE_CURRENT_BINARY_DIR}/formal_cut_sweep)
  set_tests_properties(Formal.CutSweepChecks PROPERTIES TIMEOUT 300)
else()
  message(STATUS "yosys or python3 not found: Formal.VldWithDone, Formal.U1SweepChecks and Formal.CutSweepChecks are not registered")
endif()
# Switching activity and energy per control step (issue 10 item 6): the SAIF library on a
# hand-written VCD (test_saif), the energy estimate's arithmetic (ci/energy.py) on a hand-made
# fixture with known answers, and `mppi regress --saif` end to end on the ci design.
mppi_test(test_saif SOURCES test_saif.cpp LIBS mppi_common)
find_program(MPPI_PYTHON3 python3)
if(MPPI_PYTHON3)
  add_test(NAME Energy.EstimateArithmetic
           COMMAND ${MPPI_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/energy/energy_check.py ${PROJECT_SOURCE_DIR}/ci/energy.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/energy ${CMAKE_CURRENT_BINARY_DIR}/energy_check)
endif()
if(verilator_FOUND)
  add_test(NAME Reports.SaifActivity
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reports/saif_check.sh $<TARGET_FILE:mppi>
                   ${PROJECT_SOURCE_DIR}/vectors/transactions_ci ${CMAKE_CURRENT_BINARY_DIR}/saif_check)
endif()
