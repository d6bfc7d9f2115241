# firmware/: the robot's program. Two builds from this one file:
# - inside tiki's top-level build (the host): the packet format (tiki::firmware_protocol, used by
#   services/radio), the core as a host library (tiki::firmware_core), their GoogleTest tests, and
#   the cross build below as an ExternalProject with the QEMU runs registered as ctest tests;
# - configured on its own with cmake/arm-none-eabi.cmake (what the ExternalProject does): the
#   STM32H743 elf with a size report, and the test programs for QEMU's Cortex-M7 (cmake/cross.cmake).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(tiki_firmware C CXX)
  include(cmake/sources.cmake)
  include(cmake/cross.cmake)
  return()
endif()

include(cmake/sources.cmake)

add_library(tiki_firmware_protocol INTERFACE)
target_include_directories(tiki_firmware_protocol INTERFACE protocol/include)
target_compile_features(tiki_firmware_protocol INTERFACE cxx_std_17)
add_library(tiki::firmware_protocol ALIAS tiki_firmware_protocol)

# The core for the host (tests; and whatever wants to simulate a robot), as C++17 like the target.
add_library(tiki_firmware_core STATIC ${TIKI_FW_CORE_SOURCES})
target_include_directories(tiki_firmware_core PUBLIC core/include hal/include)
target_link_libraries(tiki_firmware_core PUBLIC tiki::firmware_protocol)
set_target_properties(tiki_firmware_core PROPERTIES CXX_STANDARD 17)
tiki_warnings(tiki_firmware_core)
add_library(tiki::firmware_core ALIAS tiki_firmware_core)

add_subdirectory(tests)

# The cross build and its tests on the emulated Cortex-M7: only where the tools are installed
# (deploy/install-deps.sh installs them).
find_program(TIKI_ARM_CXX arm-none-eabi-g++)
find_program(TIKI_QEMU_ARM qemu-system-arm)
if(TIKI_ARM_CXX)
  include(ExternalProject)
  set(TIKI_FW_ARM_DIR ${CMAKE_BINARY_DIR}/firmware-arm)
  ExternalProject_Add(firmware_arm
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
    BINARY_DIR ${TIKI_FW_ARM_DIR}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
               -DCMAKE_BUILD_TYPE=RelWithDebInfo
    BUILD_ALWAYS ON
    USES_TERMINAL_BUILD ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${TIKI_FW_ARM_DIR}/tiki-firmware-stm32h743.elf
                     ${TIKI_FW_ARM_DIR}/firmware_protocol_qemu.elf
                     ${TIKI_FW_ARM_DIR}/firmware_core_qemu.elf)
  message(STATUS "tiki: robot firmware cross build with ${TIKI_ARM_CXX}")
  if(TIKI_QEMU_ARM)
    foreach(suite protocol core)
      add_test(NAME firmware_${suite}_qemu
               COMMAND ${TIKI_QEMU_ARM} -M mps2-an500 -nographic -monitor none -serial none
                       -semihosting -kernel ${TIKI_FW_ARM_DIR}/firmware_${suite}_qemu.elf)
      set_tests_properties(firmware_${suite}_qemu PROPERTIES TIMEOUT 60
                           FAIL_REGULAR_EXPRESSION "\\[ FAIL \\]|FAULT:")
    endforeach()
    message(STATUS "tiki: firmware tests on QEMU's Cortex-M7 with ${TIKI_QEMU_ARM}")
  else()
    message(STATUS "tiki: no qemu-system-arm: the firmware's tests on the emulated Cortex-M7 are "
                   "skipped (deploy/install-deps.sh installs it)")
  endif()
else()
  message(STATUS "tiki: no arm-none-eabi-g++: the robot firmware's cross build and its QEMU tests "
                 "are skipped (deploy/install-deps.sh installs them)")
endif()
