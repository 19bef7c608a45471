# One bad-input case of the `mppi` program (the cases are in cases.cmake):
#   cmake -DMPPI=<mppi> -DCASE=<name> -DWORK=<scratch dir> -DSRC=<source dir> -P run_bad_input.cmake
# The case crafts its bad files in WORK and names the arguments and the expected text. Passes
# only when mppi exits with a non-zero status (not a signal, not a timeout), writes exactly one
# line to stderr, "mppi: error: ..." containing the expected text, and leaves WORK/out empty
# (no report, partial or temporary).
cmake_minimum_required(VERSION 3.25)
foreach(v IN ITEMS MPPI CASE WORK SRC)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_bad_input.cmake: -D${v}=... is required")
  endif()
endforeach()

set(TRACK ${SRC}/vectors/tracks/track1.csv)                  # a valid track (rows from line 11)
set(VECTORS ${SRC}/vectors/transactions/track1_start00.txt)  # a valid transaction file (profile paper)
set(OUT ${WORK}/out)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${OUT})

# The lines of `src` with line `number` (1-based) replaced by `text`, written to `dst`.
function(replace_line src dst number text)
  file(STRINGS ${src} lines)
  math(EXPR index "${number} - 1")
  list(REMOVE_AT lines ${index})
  list(INSERT lines ${index} "${text}")
  list(JOIN lines "\n" content)
  file(WRITE ${dst} "${content}\n")
endfunction()

# `src` without line `number`.
function(delete_line src dst number)
  file(STRINGS ${src} lines)
  math(EXPR index "${number} - 1")
  list(REMOVE_AT lines ${index})
  list(JOIN lines "\n" content)
  file(WRITE ${dst} "${content}\n")
endfunction()

# The first `count` lines of `src`.
function(first_lines src dst count)
  file(STRINGS ${src} lines)
  list(SUBLIST lines 0 ${count} lines)
  list(JOIN lines "\n" content)
  file(WRITE ${dst} "${content}\n")
endfunction()

# The first `bytes` bytes of `src` (cut mid-line).
function(first_bytes src dst bytes)
  file(READ ${src} content LIMIT ${bytes})
  file(WRITE ${dst} "${content}")
endfunction()

# A directory holding one copy of `src` as `name`.
function(dir_with dir src name)
  file(MAKE_DIRECTORY ${dir})
  file(COPY_FILE ${src} ${dir}/${name})
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/cases.cmake)
if(NOT COMMAND case_${CASE})
  message(FATAL_ERROR "run_bad_input.cmake: no case '${CASE}' in cases.cmake")
endif()
set(args "")
set(expect "")
cmake_language(CALL case_${CASE})
if(expect STREQUAL "")
  message(FATAL_ERROR "case ${CASE} sets no expected text")
endif()

execute_process(COMMAND ${MPPI} ${args}
                WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr
                TIMEOUT 120)
string(REPLACE ";" " " shown "${args}")
set(problems "")
if(NOT status MATCHES "^[0-9]+$")
  string(APPEND problems "\n  died: ${status}")  # a signal or the timeout, as text
elseif(status EQUAL 0)
  string(APPEND problems "\n  exit status 0")
endif()
string(REGEX REPLACE "\n$" "" line "${stderr}")
if(line STREQUAL "")
  string(APPEND problems "\n  nothing on stderr")
elseif(line MATCHES "\n")
  string(APPEND problems "\n  more than one line on stderr")
elseif(NOT line MATCHES "^mppi: error: ")
  string(APPEND problems "\n  stderr does not start with 'mppi: error: '")
endif()
string(FIND "${line}" "${expect}" at)
if(at EQUAL -1)
  string(APPEND problems "\n  stderr lacks '${expect}'")
endif()
file(GLOB_RECURSE left LIST_DIRECTORIES true ${OUT}/*)
if(left)
  string(APPEND problems "\n  left in the output directory: ${left}")
endif()
if(problems)
  message(FATAL_ERROR "mppi ${shown}${problems}\n  status: ${status}\n  stderr:\n${stderr}")
endif()
message(STATUS "ok: mppi ${shown}\n  ${line}")
