#include "board.hpp"

#include "registers.hpp"

namespace tiki::fw::stm32 {

namespace {

constexpr std::uint32_t kPwmTop = kCoreHz / 20000 - 1;  // 20 kHz motor PWM
constexpr std::uintptr_t kEncoderTimers[hal::kWheels] = {kTim2, kTim3, kTim4, kTim5};

void pin_mode(char port, int pin, std::uint32_t mode) {
  volatile std::uint32_t& moder = reg(gpio(port) + kGpioModer);
  moder = (moder & ~(3U << (2 * pin))) | (mode << (2 * pin));
}
void pin_af(char port, int pin, std::uint32_t af) {
  pin_mode(port, pin, 2);
  volatile std::uint32_t& afr = reg(gpio(port) + (pin < 8 ? kGpioAfrl : kGpioAfrh));
  const int shift = 4 * (pin % 8);
  afr = (afr & ~(0xFU << shift)) | (af << shift);
}
void pin_pull(char port, int pin, std::uint32_t pull) {
  volatile std::uint32_t& pupdr = reg(gpio(port) + kGpioPupdr);
  pupdr = (pupdr & ~(3U << (2 * pin))) | (pull << (2 * pin));
}
void pin_write(char port, int pin, bool high) {
  reg(gpio(port) + kGpioBsrr) = high ? (1U << pin) : (1U << (pin + 16));
}
bool pin_read(char port, int pin) { return (reg(gpio(port) + kGpioIdr) & (1U << pin)) != 0; }

void output(char port, int pin, bool initial) {
  pin_write(port, pin, initial);
  pin_mode(port, pin, 1);
}

std::uint32_t adc_read(std::uint32_t channel) {
  reg(kAdc3 + kAdcSqr1) = channel << 6;  // one conversion: SQ1 = channel
  reg(kAdc3 + kAdcCr) |= 1U << 2;        // ADSTART
  for (int guard = 0; guard < 10000 && (reg(kAdc3 + kAdcIsr) & (1U << 2)) == 0; ++guard) {
  }
  return reg(kAdc3 + kAdcDr) & 0xFFFFU;  // reading DR clears EOC
}

void init_pwm_timer(std::uintptr_t tim, int channels) {
  reg(tim + kTimPsc) = 0;
  reg(tim + kTimArr) = kPwmTop;
  std::uint32_t ccmr1 = 0;
  std::uint32_t ccmr2 = 0;
  std::uint32_t ccer = 0;
  for (int ch = 0; ch < channels; ++ch) {
    const std::uint32_t mode = (kOcPwm1 << 4) | (1U << 3);  // PWM 1, preload
    if (ch < 2) ccmr1 |= mode << (8 * ch);
    else ccmr2 |= mode << (8 * (ch - 2));
    ccer |= 1U << (4 * ch);
    reg(tim + kTimCcr1 + 4U * static_cast<unsigned>(ch)) = 0;
  }
  reg(tim + kTimCcmr1) = ccmr1;
  reg(tim + kTimCcmr2) = ccmr2;
  reg(tim + kTimCcer) = ccer;
  reg(tim + kTimBdtr) = 1U << 15;  // MOE
  reg(tim + kTimEgr) = 1;          // load the preloads
  reg(tim + kTimCr1) = (1U << 7) | 1U;
}

}  // namespace

void Board::init() {
  reg(kRccAhb4enr) |= 0x7FU | (1U << 24);  // GPIOA..G, ADC3
  reg(kRccAhb4enr) |= 1U << 7;             // GPIOH
  reg(kRccApb1lenr) |= 0x1FU | (1U << 17); // TIM2..6, USART2
  reg(kRccApb2enr) |= 0x3U | (1U << 16);   // TIM1, TIM8, TIM15
  const std::uint32_t readback = reg(kRccApb2enr);  // the enables take effect before first use
  (void)readback;

  // Everything that can move or fire starts off.
  for (int pin = 0; pin <= 4; ++pin) output('E', pin, false);  // directions, wheel enable
  output('E', 7, false);                                       // dribbler enable
  output('F', 0, false);                                       // charger
  output('F', 1, false);                                       // bleeder
  pin_mode('F', 2, 0);                                         // ball sensor
  pin_pull('F', 2, 2);
  for (int pin = 0; pin <= 4; ++pin) {                         // id switch, power-off request
    pin_mode('G', pin, 0);
    pin_pull('G', pin, 1);
  }

  for (int pin = 8; pin <= 11; ++pin) pin_af('A', pin, 1);  // TIM1 CH1-4
  init_pwm_timer(kTim1, 4);
  pin_af('C', 6, 3);  // TIM8 CH1
  init_pwm_timer(kTim8, 1);

  pin_af('A', 0, 1);
  pin_af('A', 1, 1);
  pin_af('A', 6, 2);
  pin_af('A', 7, 2);
  pin_af('D', 12, 2);
  pin_af('D', 13, 2);
  pin_af('H', 10, 2);
  pin_af('H', 11, 2);
  for (std::uintptr_t tim : kEncoderTimers) {
    reg(tim + kTimCcmr1) = (1U << 0) | (3U << 4) | (1U << 8) | (3U << 12);  // TI1, TI2, filtered
    reg(tim + kTimSmcr) = 3;                                                // encoder mode 3: x4
    reg(tim + kTimArr) = 0xFFFFFFFFU;  // 16-bit timers keep the low half
    reg(tim + kTimCr1) = 1;
  }

  // Kicker pulses: TIM15 at 1 MHz in one-pulse mode, both outputs forced low until a kick.
  pin_pull('E', 5, 2);
  pin_pull('E', 6, 2);
  pin_af('E', 5, 4);
  pin_af('E', 6, 4);
  reg(kTim15 + kTimPsc) = kCoreHz / 1000000 - 1;
  reg(kTim15 + kTimCcmr1) = (kOcForceLow << 4) | (kOcForceLow << 12);
  reg(kTim15 + kTimCcr1) = 1;
  reg(kTim15 + kTimCcr1 + 4) = 1;
  reg(kTim15 + kTimCcer) = (1U << 0) | (1U << 4);
  reg(kTim15 + kTimBdtr) = 1U << 15;
  reg(kTim15 + kTimCr1) = 1U << 3;  // OPM, stopped

  // ADC3 on per_ck (HSI 64 MHz) / 4 = 16 MHz: out of deep power-down, regulator on, calibrate,
  // enable. Channels 5 (battery) and 9 (capacitor), 32.5 cycles of sampling.
  reg(kRccD3ccipr) = (reg(kRccD3ccipr) & ~(3U << 16)) | (2U << 16);
  reg(kAdc3CommonCcr) = 2U << 18;
  reg(kAdc3 + kAdcCr) = 1U << 28;  // DEEPPWD off, ADVREGEN on
  for (int guard = 0; guard < 100000 && (reg(kAdc3 + kAdcIsr) & (1U << 12)) == 0; ++guard) {
  }
  reg(kAdc3 + kAdcCr) |= 2U << 8;  // BOOST for 12.5..25 MHz
  reg(kAdc3 + kAdcCr) |= (1U << 16) | (1U << 31);
  for (int guard = 0; guard < 1000000 && (reg(kAdc3 + kAdcCr) & (1U << 31)) != 0; ++guard) {
  }
  reg(kAdc3 + kAdcPcsel) = (1U << 5) | (1U << 9);
  reg(kAdc3 + kAdcSmpr1) = (4U << 15) | (4U << 27);
  reg(kAdc3 + kAdcIsr) = 1;  // clear ADRDY
  reg(kAdc3 + kAdcCr) |= 1;  // ADEN
  for (int guard = 0; guard < 100000 && (reg(kAdc3 + kAdcIsr) & 1U) == 0; ++guard) {
  }

  // Radio UART.
  pin_af('D', 5, 7);
  pin_af('D', 6, 7);
  reg(kUsart2 + kUsartBrr) = (kCoreHz + kRadioBaud / 2) / kRadioBaud;
  reg(kUsart2 + kUsartCr1) = (1U << 0) | (1U << 2) | (1U << 3) | (1U << 5);
  nvic_enable(kIrqUsart2, 0x40);  // above the tick: no byte is lost while the core runs

  // Cycle counter for micros().
  reg(kDemcr) |= 1U << 24;
  reg(kDwtLar) = 0xC5ACCE55;
  reg(kDwtCyccnt) = 0;
  reg(kDwtCtrl) |= 1;
}

void Board::start_tick_and_watchdog() {
  reg(kIwdg1 + kIwdgKr) = 0xCCCC;
  reg(kIwdg1 + kIwdgKr) = 0x5555;
  reg(kIwdg1 + kIwdgPr) = 0;    // LSI 32 kHz / 4
  reg(kIwdg1 + kIwdgRlr) = 400; // 50 ms
  for (int guard = 0; guard < 100000 && reg(kIwdg1 + kIwdgSr) != 0; ++guard) {
  }
  refresh_watchdog();

  reg(kTim6 + kTimPsc) = kCoreHz / 1000000 - 1;  // 1 MHz
  reg(kTim6 + kTimArr) = 999;                    // 1 kHz
  reg(kTim6 + kTimDier) = 1;
  reg(kTim6 + kTimCr1) = 1;
  nvic_enable(kIrqTim6, 0x80);
}

void Board::refresh_watchdog() { reg(kIwdg1 + kIwdgKr) = 0xAAAA; }

std::uint8_t Board::robot_id() const {
  return static_cast<std::uint8_t>(~reg(gpio('G') + kGpioIdr) & 0xFU);
}

bool Board::power_off_requested() const { return !pin_read('G', 4); }

void Board::set_wheel(int wheel, float duty) {
  if (wheel < 0 || wheel >= hal::kWheels) return;
  if (!enabled_) {
    pin_write('E', 4, true);
    enabled_ = true;
  }
  const bool reverse = duty < 0;
  float magnitude = reverse ? -duty : duty;
  if (!(magnitude <= 1.0F)) magnitude = magnitude > 1.0F ? 1.0F : 0.0F;  // NaN: off
  pin_write('E', wheel, reverse);
  reg(kTim1 + kTimCcr1 + 4U * static_cast<unsigned>(wheel)) =
      static_cast<std::uint32_t>(magnitude * static_cast<float>(kPwmTop + 1));
}

void Board::set_dribbler(float duty) {
  float d = duty > 1.0F ? 1.0F : duty;
  if (!(d > 0)) d = 0;
  pin_write('E', 7, d > 0);
  reg(kTim8 + kTimCcr1) = static_cast<std::uint32_t>(d * static_cast<float>(kPwmTop + 1));
}

void Board::disable() {
  for (int wheel = 0; wheel < hal::kWheels; ++wheel) {
    reg(kTim1 + kTimCcr1 + 4U * static_cast<unsigned>(wheel)) = 0;
  }
  reg(kTim8 + kTimCcr1) = 0;
  pin_write('E', 4, false);
  pin_write('E', 7, false);
  enabled_ = false;
}

std::uint16_t Board::count(int wheel) const {
  return static_cast<std::uint16_t>(reg(kEncoderTimers[wheel] + kTimCnt) & 0xFFFFU);
}

void Board::set_charging(bool on) { pin_write('F', 0, on); }
void Board::set_discharging(bool on) { pin_write('F', 1, on); }

void Board::fire(protocol::KickKind kind, std::uint32_t pulse_us) {
  if (kind == protocol::KickKind::None || pulse_us == 0) return;
  if ((reg(kTim15 + kTimCr1) & 1U) != 0) return;  // a pulse is still running
  const bool chip = kind == protocol::KickKind::Chip;
  reg(kTim15 + kTimCcmr1) = chip ? (kOcForceLow << 4) | (kOcPwm2 << 12)
                                 : (kOcPwm2 << 4) | (kOcForceLow << 12);
  reg(kTim15 + kTimArr) = pulse_us + 1;  // high from CNT 1 to ARR: pulse_us long
  reg(kTim15 + kTimEgr) = 1;
  reg(kTim15 + kTimCr1) = (1U << 3) | 1U;
}

bool Board::ball_present() const { return pin_read('F', 2); }

// No IMU driver yet: the tipping check gets no readings and never trips on this board.
bool Board::acceleration(float&, float&, float&) const { return false; }

void Board::sample_analog() {
  constexpr float kVolts = 3.3F / 65535.0F;
  battery_v_ = static_cast<float>(adc_read(5)) * kVolts * 10.0F;
  capacitor_v_ = static_cast<float>(adc_read(9)) * kVolts * 100.0F;
}

bool Board::receive(protocol::Frame& frame) {
  while (rx_tail_ != rx_head_) {
    const std::uint8_t b = rx_[rx_tail_ % kRing];
    ++rx_tail_;
    if (framer_.push(b) && framer_.size() == protocol::kFrameSize) {
      for (std::size_t i = 0; i < protocol::kFrameSize; ++i) frame[i] = framer_.data()[i];
      return true;
    }
  }
  return false;
}

bool Board::send(const protocol::Frame& frame) {
  std::uint8_t encoded[protocol::cobs_max_encoded(protocol::kFrameSize) + 1];
  const std::size_t n = protocol::cobs_encode(frame.data(), frame.size(), encoded);
  encoded[n] = protocol::kDelimiter;
  if (kRing - (tx_head_ - tx_tail_) < n + 1) return false;  // the module is behind: drop
  for (std::size_t i = 0; i <= n; ++i) tx_[(tx_head_ + i) % kRing] = encoded[i];
  asm volatile("dmb" ::: "memory");
  tx_head_ += static_cast<std::uint32_t>(n + 1);
  reg(kUsart2 + kUsartCr1) |= 1U << 7;  // TXEIE: the interrupt sends it
  return true;
}

void Board::on_uart_interrupt() {
  const std::uint32_t isr = reg(kUsart2 + kUsartIsr);
  if ((isr & (1U << 3)) != 0) reg(kUsart2 + kUsartIcr) = 1U << 3;  // overrun: the CRC will tell
  if ((isr & (1U << 5)) != 0) {
    const auto b = static_cast<std::uint8_t>(reg(kUsart2 + kUsartRdr));
    if (rx_head_ - rx_tail_ < kRing) {
      rx_[rx_head_ % kRing] = b;
      rx_head_ = rx_head_ + 1;
    }
  }
  if ((isr & (1U << 7)) != 0 && (reg(kUsart2 + kUsartCr1) & (1U << 7)) != 0) {
    if (tx_tail_ != tx_head_) {
      reg(kUsart2 + kUsartTdr) = tx_[tx_tail_ % kRing];
      tx_tail_ = tx_tail_ + 1;
    } else {
      reg(kUsart2 + kUsartCr1) &= ~(1U << 7);
    }
  }
}

std::uint32_t Board::micros() const { return reg(kDwtCyccnt) / (kCoreHz / 1000000); }

}  // namespace tiki::fw::stm32
