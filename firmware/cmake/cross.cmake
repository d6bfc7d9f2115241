# The cross build (configured with cmake/arm-none-eabi.cmake): the STM32H743 firmware and the
# semihosted test programs for QEMU's mps2-an500 (a Cortex-M7 with double-precision FPU).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_program(TIKI_ARM_SIZE arm-none-eabi-size REQUIRED)

set(TIKI_FW_ARCH -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard)
add_compile_options(${TIKI_FW_ARCH}
  -ffunction-sections -fdata-sections -fno-common -fno-math-errno
  -fno-tree-loop-distribute-patterns
  "$<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions;-fno-rtti;-fno-threadsafe-statics>"
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wdouble-promotion
  "$<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor;-Wold-style-cast;-Woverloaded-virtual>")
add_link_options(${TIKI_FW_ARCH} -nostartfiles --specs=nano.specs --specs=nosys.specs
                 -Wl,--gc-sections)

set(fw ${CMAKE_CURRENT_SOURCE_DIR})

add_library(fw_core STATIC ${TIKI_FW_CORE_SOURCES})
target_include_directories(fw_core PUBLIC ${fw}/core/include ${fw}/hal/include ${fw}/protocol/include)
add_library(fw_runtime OBJECT ${fw}/platform/cortex_m7/runtime.cpp)

function(tiki_fw_elf name linker_script)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:fw_runtime>)
  # Linked by gcc, not g++: Debian's arm libstdc++ package is headers only, and header-only C++
  # without exceptions or new/delete needs no C++ runtime library.
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${linker_script}
                        LINKER_LANGUAGE C)
  target_link_libraries(${name} PRIVATE fw_core m)
  target_link_options(${name} PRIVATE -T${linker_script} -Wl,-Map=${name}.map)
  # The size report: text (flash), data (flash and RAM), bss (RAM).
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${TIKI_ARM_SIZE} $<TARGET_FILE:${name}>
    COMMAND ${TIKI_ARM_SIZE} $<TARGET_FILE:${name}> > ${name}.size.txt
    VERBATIM)
endfunction()

tiki_fw_elf(tiki-firmware-stm32h743 ${fw}/platform/stm32h743/stm32h743.ld
  ${fw}/platform/stm32h743/startup.cpp ${fw}/platform/stm32h743/board.cpp
  ${fw}/platform/stm32h743/main.cpp)

foreach(suite protocol core)
  string(TOUPPER ${suite} SUITE)
  tiki_fw_elf(firmware_${suite}_qemu ${fw}/tests/qemu/mps2_an500.ld
    ${fw}/tests/qemu/startup.cpp ${fw}/tests/qemu/runner.cpp ${fw}/tests/${suite}_cases.cpp)
  target_include_directories(firmware_${suite}_qemu PRIVATE ${fw}/tests ${fw}/tests/qemu)
  target_compile_definitions(firmware_${suite}_qemu PRIVATE TIKI_FW_${SUITE}_CASES)
endforeach()
