# The Verilated datapath modules' test (../test_rtl_datapaths.cpp), a project of its own: CMake's
# verilate() runs Verilator when it is configured, so the generated Verilog must exist by then.
# tests/CMakeLists.txt configures and builds this project at build time, after
# mppi-rtl-gen-datapaths has written the modules, and passes the parent's built libraries.
cmake_minimum_required(VERSION 3.25)
project(mppi_rtl_datapaths_test LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

foreach(v MPPI_SOURCE_DIR MPPI_DATAPATHS_DIR MPPI_DATAPATHS_DIR_4NS MPPI_RTL_GEN_LIB MPPI_HLS_LIB MPPI_COMMON_LIB)
  if(NOT ${v})
    message(FATAL_ERROR "${v} is not set (this project is configured by tests/CMakeLists.txt)")
  endif()
endforeach()
set(MPPI_VERILATOR_OPT "-O3" CACHE STRING "C++ optimisation of the Verilated models")

# As the parent's MPPI_SANITIZE: its libraries are built with the sanitizers.
if(MPPI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
find_package(GTest REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# The parent build's libraries (their sources are not rebuilt here).
add_library(mppi_hls STATIC IMPORTED)
set_target_properties(mppi_hls PROPERTIES IMPORTED_LOCATION ${MPPI_HLS_LIB}
                      INTERFACE_INCLUDE_DIRECTORIES ${MPPI_SOURCE_DIR}
                      INTERFACE_LINK_LIBRARIES OpenMP::OpenMP_CXX)
add_library(mppi_common STATIC IMPORTED)
set_target_properties(mppi_common PROPERTIES IMPORTED_LOCATION ${MPPI_COMMON_LIB}
                      INTERFACE_INCLUDE_DIRECTORIES ${MPPI_SOURCE_DIR})
add_library(mppi_rtl_gen STATIC IMPORTED)
set_target_properties(mppi_rtl_gen PROPERTIES IMPORTED_LOCATION ${MPPI_RTL_GEN_LIB}
                      INTERFACE_INCLUDE_DIRECTORIES ${MPPI_SOURCE_DIR}
                      INTERFACE_LINK_LIBRARIES "mppi_hls;mppi_common")

add_executable(test_rtl_datapaths ${MPPI_SOURCE_DIR}/tests/test_rtl_datapaths.cpp)
# -Wall -Wextra for our code only: the Verilated code is not ours to keep clean.
set_source_files_properties(${MPPI_SOURCE_DIR}/tests/test_rtl_datapaths.cpp PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra")
target_include_directories(test_rtl_datapaths PRIVATE ${MPPI_SOURCE_DIR} ${MPPI_DATAPATHS_DIR} ${MPPI_DATAPATHS_DIR_4NS})
target_link_libraries(test_rtl_datapaths PRIVATE mppi_rtl_gen GTest::gtest GTest::gtest_main)
# Every module at 5 ns (V<module>) and at 4 ns (V<module>_4ns).
foreach(m noise rollout weight seed)
  verilate(test_rtl_datapaths SOURCES ${MPPI_DATAPATHS_DIR}/${m}.v PREFIX V${m} TOP_MODULE ${m}
           VERILATOR_ARGS -Wall OPT_FAST ${MPPI_VERILATOR_OPT} OPT_SLOW ${MPPI_VERILATOR_OPT})
  verilate(test_rtl_datapaths SOURCES ${MPPI_DATAPATHS_DIR_4NS}/${m}.v PREFIX V${m}_4ns TOP_MODULE ${m}
           VERILATOR_ARGS -Wall OPT_FAST ${MPPI_VERILATOR_OPT} OPT_SLOW ${MPPI_VERILATOR_OPT})
endforeach()
# The runtime's headers as system headers, so that -Wextra on the test does not reach them.
target_include_directories(test_rtl_datapaths SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
