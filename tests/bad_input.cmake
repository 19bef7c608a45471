# Bad input: the parsers on crafted malformed files and parameters (GoogleTest), the `mppi`
# program on the same (one error line, non-zero exit, no report left behind), and the fuzz
# targets' corpus replayed through the same entry points libFuzzer uses.
mppi_test(test_bad_input SOURCES test_bad_input.cpp LIBS mppi_vectors mppi_hls)

# The CLI cases: every macro(case_<Name>) of bad_input/cases.cmake, run by run_bad_input.cmake.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/cases.cmake bad_input_cases)
string(REGEX MATCHALL "macro\\(case_[A-Za-z0-9]+\\)" bad_input_cases "${bad_input_cases}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/cases.cmake)
foreach(m IN LISTS bad_input_cases)
  string(REGEX REPLACE "macro\\(case_([A-Za-z0-9]+)\\)" "\\1" name "${m}")
  add_test(NAME BadInput.Cli.${name}
           COMMAND ${CMAKE_COMMAND} -DMPPI=$<TARGET_FILE:mppi> -DCASE=${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_input/${name} -DSRC=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run_bad_input.cmake)
endforeach()

# Fuzzing (tests/fuzz/): the corpus replayed through each fuzz entry point with the ordinary
# compiler, always (with the recorded vectors and tracks as further valid inputs); the libFuzzer
# binaries themselves only with -DMPPI_FUZZ=ON and clang (ci/fuzz.sh).
option(MPPI_FUZZ "Build the libFuzzer targets of the parsers (clang only)" OFF)
set(fuzz_inputs_transaction_file ${PROJECT_SOURCE_DIR}/vectors/transactions)
set(fuzz_inputs_track ${PROJECT_SOURCE_DIR}/vectors/tracks)
set(fuzz_test_transaction_file TransactionFile)
set(fuzz_test_track Track)
foreach(target IN ITEMS transaction_file track)
  add_executable(fuzz_replay_${target} fuzz/replay_corpus.cpp fuzz/fuzz_${target}.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE mppi_vectors)
  add_test(NAME Fuzz.ReplayCorpus.${fuzz_test_${target}}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target} ${fuzz_inputs_${target}})
endforeach()
if(MPPI_FUZZ)
  add_subdirectory(fuzz)
endif()
