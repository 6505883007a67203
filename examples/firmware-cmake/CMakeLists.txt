# A firmware-style project whose build regenerates its robot's kinematics with tripgen.
#   cmake -S examples/firmware-cmake -B build/firmware [-DCMAKE_PREFIX_PATH=/path/to/venv]
#   cmake --build build/firmware
#   build/firmware/arm_firmware
cmake_minimum_required(VERSION 3.16)
project(arm_firmware C)

set(ARM_MODEL ${CMAKE_CURRENT_SOURCE_DIR}/../../tripgen/robots/ur5.urdf CACHE FILEPATH
    "the robot model tripgen generates the kinematics of")
set(ARM_REAL float CACHE STRING "float or double")

# tripgenConfig.cmake, which `pip install tripgen` puts in <venv>/share/tripgen/cmake: found
# through PATH in an activated venv, else pass -DCMAKE_PREFIX_PATH=/path/to/venv
find_package(tripgen QUIET)
if(NOT tripgen_FOUND)
  message(FATAL_ERROR "tripgen not found: pip install tripgen, then activate its venv or pass "
                      "-DCMAKE_PREFIX_PATH=/path/to/venv (or -Dtripgen_DIR=\"$(tripgen glue cmake-dir)\")")
endif()

tripgen_generate(arm_kinematics MODEL ${ARM_MODEL} NAME arm
                 OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/arm REAL ${ARM_REAL}
                 ENDEFFECTORS tool0)

add_executable(arm_firmware main.c)
set_property(TARGET arm_firmware PROPERTY C_STANDARD 99)
target_compile_options(arm_firmware PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Werror)
target_link_libraries(arm_firmware PRIVATE arm_kinematics)
