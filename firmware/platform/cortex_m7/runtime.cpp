// What runs before main on a bare Cortex-M7 (built with -nostartfiles): turn the FPU on (before
// any code that may touch a floating-point register), copy .data from flash, zero .bss, run the
// static constructors of .preinit_array and .init_array, then tiki_fw_main (the program's main:
// ISO C++ does not let a program call main itself). Shared by the STM32H743
// firmware and the QEMU test programs; each brings its own vector table and linker script.
#include <cstdint>

extern "C" {
// From the linker script.
extern std::uint32_t _sidata;
extern std::uint32_t _sdata;
extern std::uint32_t _edata;
extern std::uint32_t _sbss;
extern std::uint32_t _ebss;
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

// The program: the robot's firmware or a test runner.
int tiki_fw_main();
// Called with its return value; the board decides what that means (QEMU: exit code).
void tiki_fw_main_returned(int code);

// libc's __libc_init_array would call these; we walk the arrays ourselves, but keep the symbols.
void _init() {}
void _fini() {}

// A pure virtual call is a bug: stop here (the watchdog resets a real board).
void __cxa_pure_virtual() {
  for (;;) {
  }
}

[[noreturn]] void tiki_fw_reset_c();

// The reset vector. Naked: nothing may run before CPACR grants CP10/CP11 (the FPU).
__attribute__((naked, noreturn)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n\t"  // SCB->CPACR
      "ldr r1, [r0]\n\t"
      "orr r1, r1, #(0xF << 20)\n\t"
      "str r1, [r0]\n\t"
      "dsb\n\t"
      "isb\n\t"
      "b tiki_fw_reset_c\n\t");
}

__attribute__((used, noreturn)) void tiki_fw_reset_c() {
  // Volatile pointers: GCC must not turn these loops into memcpy/memset calls (which would run
  // before .data exists; -fno-tree-loop-distribute-patterns says the same for the whole file).
  volatile std::uint32_t* src = &_sidata;
  for (volatile std::uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (volatile std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  for (void (**f)() = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  tiki_fw_main_returned(tiki_fw_main());
  for (;;) {
  }
}

}  // extern "C"
