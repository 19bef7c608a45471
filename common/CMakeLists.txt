# common/: the helpers every part uses (atomic file writes, text trimming and escaping, bounded
# file reading, VCD to SAIF), one definition each. Depends on nothing.
add_library(mppi_common STATIC
  atomic_file.cpp
  text.cpp
  text_input.cpp
  saif.cpp
)
target_include_directories(mppi_common PUBLIC ${PROJECT_SOURCE_DIR})
