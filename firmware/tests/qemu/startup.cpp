// The vector table of the QEMU test programs (mps2-an500: code at 0x0, RAM at 0x20000000) and
// what a fault or the end of main means there: a semihosted exit with a code ctest sees.
#include <cstdint>

#include "semihost.hpp"

extern "C" {
extern std::uint32_t _estack;
void Reset_Handler();

void tiki_fw_main_returned(int code) { tiki::fw::semihost::exit(code); }

void fault_handler() {
  tiki::fw::semihost::write("FAULT: hard fault, memory fault, bus fault or usage fault\n");
  tiki::fw::semihost::exit(100);
}

void unexpected_handler() {
  tiki::fw::semihost::write("FAULT: unexpected interrupt\n");
  tiki::fw::semihost::exit(101);
}

using Handler = void (*)();
__attribute__((section(".vectors"), used)) const Handler kVectors[16] = {
    reinterpret_cast<Handler>(&_estack),  // initial stack pointer
    Reset_Handler,
    unexpected_handler,  // NMI
    fault_handler,       // HardFault
    fault_handler,       // MemManage
    fault_handler,       // BusFault
    fault_handler,       // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    unexpected_handler,  // SVCall
    unexpected_handler,  // DebugMonitor
    nullptr,
    unexpected_handler,  // PendSV
    unexpected_handler,  // SysTick
};
}
