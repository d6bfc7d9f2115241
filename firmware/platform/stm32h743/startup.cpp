// The STM32H743's vector table: the Cortex-M7 exceptions and the 150 interrupts, of which the
// firmware uses two (TIM6: the 1 kHz control tick; USART2: the radio). Everything else, and any
// fault, stops in a loop with the motors unpowered, and the independent watchdog resets the chip.
#include <cstdint>

#include "registers.hpp"

extern "C" {
extern std::uint32_t _estack;
void Reset_Handler();
void TIM6_DAC_IRQHandler();
void USART2_IRQHandler();

void tiki_fw_main_returned(int) {
  for (;;) {
  }
}

// A fault: unpower the wheels and the dribbler (TIM1, TIM8 outputs off) and wait for the watchdog.
void Fault_Handler() {
  using namespace tiki::fw::stm32;
  reg(kTim1 + kTimBdtr) = 0;
  reg(kTim8 + kTimBdtr) = 0;
  reg(kTim15 + kTimBdtr) = 0;
  for (;;) {
  }
}

using Handler = void (*)();
struct VectorTable {
  const void* stack;
  Handler core[15];
  Handler irq[tiki::fw::stm32::kIrqCount];
};

constexpr VectorTable make_table() {
  VectorTable t{&_estack, {}, {}};
  t.core[0] = Reset_Handler;
  for (int i = 1; i < 15; ++i) t.core[i] = Fault_Handler;
  t.core[6] = nullptr;  // reserved entries 7..10, 13
  t.core[7] = nullptr;
  t.core[8] = nullptr;
  t.core[9] = nullptr;
  t.core[12] = nullptr;
  for (Handler& h : t.irq) h = Fault_Handler;
  t.irq[tiki::fw::stm32::kIrqTim6] = TIM6_DAC_IRQHandler;
  t.irq[tiki::fw::stm32::kIrqUsart2] = USART2_IRQHandler;
  return t;
}

__attribute__((section(".vectors"), used)) const VectorTable kVectors = make_table();
}
