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
string(REPLACE "\n" ";" TRIPGEN_DEPENDS "${_tripgen_deps}")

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
  if(TG_MODEL MATCHES "\\.(urdf|xacro|xml|dh\\.json|dh\\.yaml|dh\\.yml)$")
    list(APPEND model_files ${TG_MODEL})
  elseif(TG_MODEL MATCHES "^(.*\\.py):[^:]+$")
    list(APPEND model_files ${CMAKE_MATCH_1})
  endif()
  set(ee_args)
  foreach(ee IN LISTS TG_ENDEFFECTORS)
    list(APPEND ee_args --endeffector ${ee})
  endforeach()
  set(sources ${TG_OUT}/${TG_NAME}.c ${TG_OUT}/${TG_NAME}_kernels.c ${TG_OUT}/${TG_NAME}_rt_util.c
              ${TG_OUT}/${TG_NAME}_rt_closed.c ${TG_OUT}/${TG_NAME}_rt_closure.c
              ${TG_OUT}/${TG_NAME}_rt_ik.c ${TG_OUT}/${TG_NAME}_rt_math.c)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}.tripgen-stamp)
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${sources} ${TG_OUT}/${TG_NAME}.h ${TG_OUT}/${TG_NAME}_kernels.h
               ${TG_OUT}/${TG_NAME}_rt.h ${TG_OUT}/${TG_NAME}_rt_config.h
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
    set_source_files_properties(${TG_OUT}/${TG_NAME}_kernels.c PROPERTIES
                                COMPILE_OPTIONS -Wno-unused-parameter)
  endif()
  if(NOT MSVC)
    target_link_libraries(${target} PUBLIC m)
  endif()
endfunction()
