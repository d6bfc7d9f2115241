// The STM32H743 main board behind the hal interfaces. Pin map (the robot's main board):
//   wheels      TIM1 CH1-4 PWM on PA8 PA9 PA10 PA11 (AF1), 20 kHz; direction PE0-PE3; enable PE4
//   dribbler    TIM8 CH1 PWM on PC6 (AF3); enable PE7
//   encoders    TIM2 PA0/PA1 (AF1), TIM3 PA6/PA7 (AF2), TIM4 PD12/PD13 (AF2), TIM5 PH10/PH11 (AF2)
//   kicker      charger enable PF0, bleeder PF1, solenoid pulses TIM15 one-pulse CH1 PE5 (flat),
//               CH2 PE6 (chip) (AF4), 1 us resolution
//   sensors     ball light barrier PF2 (high: ball); battery PF3 = ADC3 INP5 (divider 1:10);
//               capacitor PF4 = ADC3 INP9 (divider 1:100)
//   radio       UART radio module on USART2 PD5 (TX) / PD6 (RX) (AF7), 460800 baud, COBS-framed
//   id switch   PG0-PG3 (pulled up, closed = 0); power-off request PG4 (low)
// Clocks: the reset state, HSI at 64 MHz for the core and every bus (enough for a 1 kHz loop;
// a PLL set-up is a later step). The independent watchdog resets the chip if the 1 kHz tick stops
// for 50 ms. Written against RM0433 and compiled in CI; not yet run on a board.
#pragma once

#include <cstdint>

#include "tiki/fw/hal/hal.hpp"
#include "tiki/protocol/cobs.hpp"

namespace tiki::fw::stm32 {

inline constexpr std::uint32_t kCoreHz = 64000000;
inline constexpr std::uint32_t kRadioBaud = 460800;

class Board final : public hal::Motors,
                    public hal::Encoders,
                    public hal::Kicker,
                    public hal::BallSensor,
                    public hal::Battery,
                    public hal::Imu,
                    public hal::Radio,
                    public hal::Clock {
 public:
  void init();  // clocks, pins, timers, ADC, UART, cycle counter (not the tick or the watchdog)
  void start_tick_and_watchdog();
  static void refresh_watchdog();
  std::uint8_t robot_id() const;
  hal::Board board() { return {*this, *this, *this, *this, *this, *this, *this, *this}; }
  bool power_off_requested() const;

  void set_wheel(int wheel, float duty) override;
  void set_dribbler(float duty) override;
  void disable() override;
  std::uint16_t count(int wheel) const override;
  float capacitor_v() const override { return capacitor_v_; }
  void set_charging(bool on) override;
  void set_discharging(bool on) override;
  void fire(protocol::KickKind kind, std::uint32_t pulse_us) override;
  bool ball_present() const override;
  float voltage_v() const override { return battery_v_; }
  bool acceleration(float& x, float& y, float& z) const override;
  bool receive(protocol::Frame& frame) override;
  bool send(const protocol::Frame& frame) override;
  std::uint32_t micros() const override;

  // Once per tick, before the core: the two ADC conversions.
  void sample_analog();
  // From the USART2 interrupt.
  void on_uart_interrupt();

 private:
  static constexpr std::uint32_t kRing = 256;  // power of two
  volatile std::uint8_t rx_[kRing] = {};
  volatile std::uint32_t rx_head_ = 0;  // written by the interrupt
  volatile std::uint32_t rx_tail_ = 0;
  volatile std::uint8_t tx_[kRing] = {};
  volatile std::uint32_t tx_head_ = 0;
  volatile std::uint32_t tx_tail_ = 0;  // written by the interrupt
  protocol::CobsReceiver<protocol::kFrameSize> framer_;
  float battery_v_ = 0;
  float capacitor_v_ = 0;
  bool enabled_ = false;
};

}  // namespace tiki::fw::stm32
