// The STM32H743 registers this firmware uses, from the reference manual (RM0433); Debian ships no
// CMSIS or vendor headers, so these are written out here: base addresses, offsets and the bits
// set. Accessed through reg(), a volatile 32-bit reference.
#pragma once

#include <cstdint>

namespace tiki::fw::stm32 {

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

// --- Cortex-M7 core ------------------------------------------------------------------------------
inline constexpr std::uintptr_t kNvicIser = 0xE000E100;  // + 4 per 32 interrupts
inline constexpr std::uintptr_t kNvicIpr = 0xE000E400;   // one byte per interrupt
inline constexpr std::uintptr_t kScbAircr = 0xE000ED0C;
inline constexpr std::uintptr_t kDemcr = 0xE000EDFC;     // bit 24 TRCENA
inline constexpr std::uintptr_t kDwtCtrl = 0xE0001000;   // bit 0 CYCCNTENA
inline constexpr std::uintptr_t kDwtCyccnt = 0xE0001004;
inline constexpr std::uintptr_t kDwtLar = 0xE0001FB0;    // write 0xC5ACCE55 to unlock

// Interrupt numbers (RM0433 table 142).
inline constexpr int kIrqUsart2 = 38;
inline constexpr int kIrqTim6 = 54;
inline constexpr int kIrqCount = 150;

// --- Reset and clock control ---------------------------------------------------------------------
inline constexpr std::uintptr_t kRcc = 0x58024400;
inline constexpr std::uintptr_t kRccD3ccipr = kRcc + 0x58;  // bits 17:16 ADCSEL
inline constexpr std::uintptr_t kRccAhb4enr = kRcc + 0xE0;  // GPIOA..K bits 0..10, ADC3 bit 24
inline constexpr std::uintptr_t kRccApb1lenr = kRcc + 0xE8; // TIM2..7 bits 0..5, USART2 bit 17
inline constexpr std::uintptr_t kRccApb2enr = kRcc + 0xF0;  // TIM1 bit 0, TIM8 bit 1, TIM15 bit 16

// --- GPIO (one block per port, 0x400 apart from GPIOA) -------------------------------------------
inline constexpr std::uintptr_t kGpioA = 0x58020000;
constexpr std::uintptr_t gpio(char port) { return kGpioA + 0x400U * static_cast<unsigned>(port - 'A'); }
inline constexpr std::uintptr_t kGpioModer = 0x00;  // 2 bits per pin: 00 in, 01 out, 10 AF, 11 analog
inline constexpr std::uintptr_t kGpioPupdr = 0x0C;  // 2 bits per pin: 01 pull-up, 10 pull-down
inline constexpr std::uintptr_t kGpioIdr = 0x10;
inline constexpr std::uintptr_t kGpioBsrr = 0x18;   // low half sets, high half resets
inline constexpr std::uintptr_t kGpioAfrl = 0x20;   // 4 bits per pin 0..7
inline constexpr std::uintptr_t kGpioAfrh = 0x24;   // pins 8..15

// --- Timers --------------------------------------------------------------------------------------
inline constexpr std::uintptr_t kTim1 = 0x40010000;
inline constexpr std::uintptr_t kTim2 = 0x40000000;
inline constexpr std::uintptr_t kTim3 = 0x40000400;
inline constexpr std::uintptr_t kTim4 = 0x40000800;
inline constexpr std::uintptr_t kTim5 = 0x40000C00;
inline constexpr std::uintptr_t kTim6 = 0x40001000;
inline constexpr std::uintptr_t kTim8 = 0x40010400;
inline constexpr std::uintptr_t kTim15 = 0x40014000;
inline constexpr std::uintptr_t kTimCr1 = 0x00;    // bit 0 CEN, bit 3 OPM, bit 7 ARPE
inline constexpr std::uintptr_t kTimSmcr = 0x08;   // bits 2:0 SMS (011: encoder mode 3)
inline constexpr std::uintptr_t kTimDier = 0x0C;   // bit 0 UIE
inline constexpr std::uintptr_t kTimSr = 0x10;     // bit 0 UIF
inline constexpr std::uintptr_t kTimEgr = 0x14;    // bit 0 UG
inline constexpr std::uintptr_t kTimCcmr1 = 0x18;  // channel 1 bits 7:0, channel 2 bits 15:8
inline constexpr std::uintptr_t kTimCcmr2 = 0x1C;  // channels 3 and 4
inline constexpr std::uintptr_t kTimCcer = 0x20;   // CCxE at bit 4 * (x - 1)
inline constexpr std::uintptr_t kTimCnt = 0x24;
inline constexpr std::uintptr_t kTimPsc = 0x28;
inline constexpr std::uintptr_t kTimArr = 0x2C;
inline constexpr std::uintptr_t kTimCcr1 = 0x34;   // + 4 per channel
inline constexpr std::uintptr_t kTimBdtr = 0x44;   // bit 15 MOE (advanced timers, TIM15)
inline constexpr std::uint32_t kOcPwm1 = 0x6;      // OCxM: active while CNT < CCR
inline constexpr std::uint32_t kOcPwm2 = 0x7;      // active while CNT >= CCR
inline constexpr std::uint32_t kOcForceLow = 0x4;  // forced inactive

// --- USART ---------------------------------------------------------------------------------------
inline constexpr std::uintptr_t kUsart2 = 0x40004400;
inline constexpr std::uintptr_t kUsartCr1 = 0x00;  // bit 0 UE, 2 RE, 3 TE, 5 RXNEIE, 7 TXEIE
inline constexpr std::uintptr_t kUsartBrr = 0x0C;
inline constexpr std::uintptr_t kUsartIsr = 0x1C;  // bit 3 ORE, 5 RXNE, 7 TXE
inline constexpr std::uintptr_t kUsartIcr = 0x20;  // bit 3 ORECF
inline constexpr std::uintptr_t kUsartRdr = 0x24;
inline constexpr std::uintptr_t kUsartTdr = 0x28;

// --- ADC3 (battery and capacitor voltage dividers) -------------------------------------------------
inline constexpr std::uintptr_t kAdc3 = 0x58026000;
inline constexpr std::uintptr_t kAdc3CommonCcr = 0x58026308;  // bits 21:18 PRESC, 17:16 CKMODE
inline constexpr std::uintptr_t kAdcIsr = 0x00;    // bit 0 ADRDY, 2 EOC, 12 LDORDY
inline constexpr std::uintptr_t kAdcCr = 0x08;     // 0 ADEN, 2 ADSTART, 9:8 BOOST, 16 ADCALLIN,
                                                   // 28 ADVREGEN, 29 DEEPPWD, 31 ADCAL
inline constexpr std::uintptr_t kAdcSmpr1 = 0x14;  // 3 bits per channel 0..9
inline constexpr std::uintptr_t kAdcPcsel = 0x1C;  // channel preselection
inline constexpr std::uintptr_t kAdcSqr1 = 0x30;   // bits 3:0 L, 10:6 SQ1
inline constexpr std::uintptr_t kAdcDr = 0x40;

// --- Independent watchdog -------------------------------------------------------------------------
inline constexpr std::uintptr_t kIwdg1 = 0x58004800;
inline constexpr std::uintptr_t kIwdgKr = 0x00;  // 0xCCCC start, 0x5555 unlock, 0xAAAA refresh
inline constexpr std::uintptr_t kIwdgPr = 0x04;
inline constexpr std::uintptr_t kIwdgRlr = 0x08;
inline constexpr std::uintptr_t kIwdgSr = 0x0C;

inline void nvic_enable(int irq, std::uint8_t priority) {
  reinterpret_cast<volatile std::uint8_t*>(kNvicIpr)[irq] = priority;
  reg(kNvicIser + 4U * static_cast<unsigned>(irq / 32)) = 1U << (irq % 32);
}

}  // namespace tiki::fw::stm32
