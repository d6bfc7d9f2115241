// ARM semihosting (the debugger's, here QEMU's, console and exit) from Thumb code: BKPT 0xAB with
// the operation in r0 and its argument in r1.
#pragma once

#include <cstdint>

namespace tiki::fw::semihost {

inline std::uintptr_t call(std::uintptr_t op, const void* arg) {
  std::uintptr_t result;
  asm volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xAB\n\tmov %0, r0"
               : "=r"(result)
               : "r"(op), "r"(arg)
               : "r0", "r1", "memory");
  return result;
}

inline void write(const char* text) { call(0x04, text); }  // SYS_WRITE0

// SYS_EXIT_EXTENDED: QEMU exits with `code` (SYS_EXIT alone could only say 0 or 1).
[[noreturn]] inline void exit(int code) {
  const std::uintptr_t block[2] = {0x20026, static_cast<std::uintptr_t>(code)};  // ApplicationExit
  call(0x20, block);
  for (;;) {
  }
}

}  // namespace tiki::fw::semihost
