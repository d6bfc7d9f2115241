// The robot's firmware on the STM32H743: set up the board, read the id switch, and run the core
// from the 1 kHz TIM6 interrupt; the main loop only sleeps and watches the power-off request.
#include "board.hpp"
#include "registers.hpp"
#include "tiki/fw/robot.hpp"

namespace {

tiki::fw::stm32::Board g_board;
tiki::fw::Robot* g_robot = nullptr;

}  // namespace

extern "C" void TIM6_DAC_IRQHandler() {
  using namespace tiki::fw::stm32;
  reg(kTim6 + kTimSr) = 0;  // clear UIF
  Board::refresh_watchdog();
  if (g_robot != nullptr) {
    g_board.sample_analog();
    if (g_board.power_off_requested()) g_robot->shutdown();
    g_robot->tick();
  }
}

extern "C" void USART2_IRQHandler() { g_board.on_uart_interrupt(); }

extern "C" int tiki_fw_main() {
  g_board.init();
  tiki::fw::RobotConfig config;
  config.id = g_board.robot_id();
  tiki::fw::Robot robot(config, g_board.board());
  g_robot = &robot;
  g_board.start_tick_and_watchdog();
  for (;;) asm volatile("wfi");
}
