# libFuzzer targets of the transaction-file and track parsers (clang only; ci/fuzz.sh runs them).
# The parsers' sources are compiled again here with the fuzzer's coverage instrumentation and
# ASan + UBSan (UB aborts, so libFuzzer sees it as a crash); the rest of the project is untouched.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MPPI_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(mppi_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
add_library(mppi_fuzz_parsers STATIC
  ${PROJECT_SOURCE_DIR}/common/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/common/text.cpp
  ${PROJECT_SOURCE_DIR}/common/text_input.cpp
  ${PROJECT_SOURCE_DIR}/golden/params.cpp
  ${PROJECT_SOURCE_DIR}/golden/track.cpp
  ${PROJECT_SOURCE_DIR}/vectors/transaction_file.cpp
)
target_include_directories(mppi_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mppi_fuzz_parsers PUBLIC Eigen3::Eigen)
target_compile_options(mppi_fuzz_parsers PUBLIC ${mppi_fuzz_flags})

foreach(target IN ITEMS transaction_file track)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mppi_fuzz_parsers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
