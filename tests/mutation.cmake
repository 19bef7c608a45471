# Fault injection (mutation/mutation.hpp, ci/mutation.sh): the generator's own tests, and
# Mutation.Smoke: five fixed mutants of different kinds, each built as a model plugin and
# killed by a short RTL regression (tests/mutation/smoke.sh).
mppi_test(test_mutation SOURCES test_mutation.cpp LIBS mppi_mutation mppi_rtl_gen)
target_compile_definitions(test_mutation PRIVATE MPPI_RTL_ACCEL_DIR="${MPPI_RTL_ACCEL_DIR}")
add_dependencies(test_mutation rtl_accel)  # the generated paper design it mutates

find_program(MPPI_MUTATION_VERILATOR verilator)
if(MPPI_MUTATION_VERILATOR)
  add_test(NAME Mutation.Smoke
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mutation/smoke.sh $<TARGET_FILE:mppi> ${MPPI_RTL_ACCEL_DIR}/accel_ci
                   ${PROJECT_SOURCE_DIR}/verilator/build_accel_plugin.sh ${CMAKE_CURRENT_BINARY_DIR}/mutation_smoke
                   ${PROJECT_SOURCE_DIR}/vectors/transactions_ci)
  set_tests_properties(Mutation.Smoke PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()
