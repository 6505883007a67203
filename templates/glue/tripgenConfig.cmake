# tripgenConfig.cmake: find_package(tripgen) after `pip install tripgen`.
#
#   find_package(tripgen REQUIRED)      # then tripgen_generate(...) as in tripgen.cmake
#
# pip puts this file in <prefix>/share/tripgen/cmake/ and the tripgen program in <prefix>/bin/,
# where <prefix> is the venv (or ~/.local, or /usr/local).  CMake finds it when <prefix>/bin is
# on PATH (an activated venv), or with -DCMAKE_PREFIX_PATH=<prefix> or
# -Dtripgen_DIR=<prefix>/share/tripgen/cmake (`tripgen glue cmake-dir` prints it) from a fresh
# shell; the program is then looked up beside it first, so the venv need not be active.
get_filename_component(_tripgen_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
if(NOT TRIPGEN_EXECUTABLE)
  find_program(TRIPGEN_EXECUTABLE tripgen
               HINTS "${_tripgen_prefix}/bin" "${_tripgen_prefix}/Scripts")
endif()
include("${CMAKE_CURRENT_LIST_DIR}/tripgen.cmake")
set(tripgen_FOUND TRUE)
