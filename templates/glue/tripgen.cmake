# tripgen.cmake: regenerate a robot's C kinematics as part of a CMake build.
#
#   find_package(tripgen REQUIRED)   # (tripgenConfig.cmake includes this file), or
#   include(<the path `tripgen glue cmake` prints>)
#   tripgen_generate(<target> MODEL <model> NAME <prefix> OUT <dir>
#                    [REAL float|double] [ENDEFFECTORS <ee>...] [ARGS <name:=value>...]
#                    [DEPENDS <file>...])
#
# defines the static library <target> of the generated C (include directory <dir>).  The code is
# regenerated when the model file (a .urdf, .xacro, .xml or .dh.json/.dh.yaml file, or the .py of
# path/to/file.py:attribute), a DEPENDS file (list the files a model includes here) or tripgen
# itself changes; tripgen rewrites only files whose content changes.  ARGS are a .xacro model's
# arguments.
cmake_minimum_required(VERSION 3.16)

if(NOT TRIPGEN_EXECUTABLE)
  find_program(TRIPGEN_EXECUTABLE tripgen)
endif()
if(NOT TRIPGEN_EXECUTABLE)
  message(FATAL_ERROR "tripgen: the tripgen program was not found. Install it (pip install "
                      "tripgen), activate the venv it is in, or pass "
                      "-DTRIPGEN_EXECUTABLE=/path/to/venv/bin/tripgen")
endif()
execute_process(COMMAND ${TRIPGEN_EXECUTABLE} glue deps OUTPUT_VARIABLE _tripgen_deps
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _tripgen_status)
if(NOT _tripgen_status EQUAL 0)
  message(FATAL_ERROR "tripgen: ${TRIPGEN_EXECUTABLE} does not run (${_tripgen_status}); "
                      "reinstall tripgen or pass -DTRIPGEN_EXECUTABLE=/path/to/venv/bin/tripgen")
endif()
string(REPLACE "\n" ";" _tripgen_deps "${_tripgen_deps}")
set(TRIPGEN_DEPENDS "${_tripgen_deps}" CACHE INTERNAL "tripgen glue")
# the names of a generated folder's files (PREFIX for the --name) and the model files' suffixes:
# tripgen says them, so that this file never lists them
# (internal cache entries: global, so that tripgen_generate works in any directory of the project)
foreach(_tripgen_list sources kernel-sources headers model-suffixes)
  execute_process(COMMAND ${TRIPGEN_EXECUTABLE} glue ${_tripgen_list}
                  OUTPUT_VARIABLE _tripgen_names OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _tripgen_status)
  if(NOT _tripgen_status EQUAL 0 OR _tripgen_names STREQUAL "")
    message(FATAL_ERROR "tripgen: '${TRIPGEN_EXECUTABLE} glue ${_tripgen_list}' failed "
                        "(${_tripgen_status}): use the glue of that tripgen (tripgen glue cmake)")
  endif()
  string(MAKE_C_IDENTIFIER "${_tripgen_list}" _tripgen_list)
  string(REPLACE "\n" ";" _tripgen_names "${_tripgen_names}")
  set(TRIPGEN_GLUE_${_tripgen_list} "${_tripgen_names}" CACHE INTERNAL "tripgen glue")
endforeach()
set(_tripgen_suffixes)
foreach(_tripgen_suffix IN LISTS TRIPGEN_GLUE_model_suffixes)
  string(REPLACE "." "\\." _tripgen_suffix "${_tripgen_suffix}")
  list(APPEND _tripgen_suffixes "${_tripgen_suffix}")
endforeach()
list(JOIN _tripgen_suffixes "|" _tripgen_suffixes)
set(TRIPGEN_MODEL_FILE_REGEX "(${_tripgen_suffixes})$" CACHE INTERNAL "tripgen glue")

function(tripgen_generate target)
  cmake_parse_arguments(TG "" "MODEL;NAME;OUT;REAL" "ENDEFFECTORS;DEPENDS;ARGS" ${ARGN})
  foreach(required MODEL NAME OUT)
    if(NOT TG_${required})
      message(FATAL_ERROR "tripgen_generate(${target}): ${required} is required")
    endif()
  endforeach()
  if(NOT TG_REAL)
    set(TG_REAL double)
  endif()
  set(model_files ${TG_DEPENDS})
  if(TG_MODEL MATCHES "${TRIPGEN_MODEL_FILE_REGEX}")
    list(APPEND model_files ${TG_MODEL})
  elseif(TG_MODEL MATCHES "^(.*\\.py):[^:]+$")
    list(APPEND model_files ${CMAKE_MATCH_1})
  endif()
  set(ee_args)
  foreach(ee IN LISTS TG_ENDEFFECTORS)
    list(APPEND ee_args --endeffector ${ee})
  endforeach()
  if(NOT TRIPGEN_GLUE_sources)
    message(FATAL_ERROR "tripgen_generate(${target}): include tripgen.cmake "
                        "(find_package(tripgen)) first")
  endif()
  foreach(kind sources kernel_sources headers)
    set(${kind})
    foreach(name IN LISTS TRIPGEN_GLUE_${kind})
      string(REPLACE "PREFIX" "${TG_NAME}" name "${name}")
      list(APPEND ${kind} ${TG_OUT}/${name})
    endforeach()
  endforeach()
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}.tripgen-stamp)
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${sources} ${headers}
    COMMAND ${TRIPGEN_EXECUTABLE} generate ${TG_MODEL} ${TG_ARGS} --name ${TG_NAME} --out ${TG_OUT}
            --real ${TG_REAL} ${ee_args}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${model_files} ${TRIPGEN_DEPENDS}
    COMMENT "tripgen: generating ${TG_NAME} from ${TG_MODEL}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${stamp})
  add_library(${target} STATIC ${sources})
  add_dependencies(${target} ${target}_generate)
  target_include_directories(${target} PUBLIC ${TG_OUT})
  set_source_files_properties(${sources} PROPERTIES GENERATED TRUE)
  if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    # (casadi's kernels take parameters they do not use)
    set_source_files_properties(${kernel_sources} PROPERTIES COMPILE_OPTIONS -Wno-unused-parameter)
  endif()
  if(NOT MSVC)
    target_link_libraries(${target} PUBLIC m)
  endif()
endfunction()
