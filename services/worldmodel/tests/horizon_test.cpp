// The prediction horizon on grSim's real vision clock (its own time, about 0.98 of ours), mapped
// by tiki-vision's clock model: the world is predicted as far as the frames are really old, not
// the maximum, so a fast robot comes out where it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tiki/common/seq.hpp"
#include "tiki/vision/clock_sync.hpp"
#include "tiki/worldmodel/world_builder.hpp"

using namespace tiki;

TEST(PredictionHorizon, FollowsGrSimsClockThroughTheVisionsModel) {
  std::ifstream in(std::string(TIKI_PEERS_DIR) + "/grsim_vision_clock.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  vision::ClockSync clock;
  worldmodel::WorldBuilder world({});
  std::map<int, double> first;  // a frame's first packet: grSim's step on our clock
  constexpr double kSpeed = 2.0;  // m per grSim second, along x
  double t0 = -1;
  std::vector<double> horizon_error, position_error;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream l(line);
    double recv = 0, t_capture = 0, t_sent = 0;
    int camera = 0, frame = 0;
    l >> recv >> camera >> frame >> t_capture >> t_sent;
    first.emplace(frame, recv);
    if (t0 < 0) t0 = t_capture;
    clock.update(t_sent, recv);
    dds::Sample<tiki_msg_VisionFrame> f(&tiki_msg_VisionFrame_desc);
    f->camera_id = static_cast<std::uint32_t>(camera);
    f->t_capture = clock.map(t_capture, t_sent, recv).t_capture;
    tiki_msg_VisionRobot r{};
    r.id = 1;
    r.pos = {-5.0 + kSpeed * std::fmod(t_capture - t0, 5.0), 0.0};  // across the field, again
    r.confidence = 1;
    push(f->robots_blue, r);
    if (!world.add_frame(*f)) continue;
    const auto w = world.build(recv);
    if (t_capture - t0 < 1.0 || std::fmod(t_capture - t0, 5.0) < 1.0) continue;  // filter settles
    horizon_error.push_back(std::abs((w->t_state - w->t_capture) - (recv - first.at(frame))));
    ASSERT_EQ(view(w->ours).size(), 1u);
    position_error.push_back(std::abs(view(w->ours)[0].pos.x - r.pos.x));
  }
  ASSERT_GT(horizon_error.size(), 2000u);
  std::sort(horizon_error.begin(), horizon_error.end());
  std::sort(position_error.begin(), position_error.end());
  const double h_p99 = horizon_error[horizon_error.size() * 99 / 100];
  const double p_med = position_error[position_error.size() / 2];
  std::printf("horizon error p99 %.2f ms, max %.2f ms; robot at 2 m/s off by %.1f mm (median)\n",
              h_p99 * 1e3, horizon_error.back() * 1e3, p_med * 1e3);
  EXPECT_LT(h_p99, 0.008);
  EXPECT_LT(horizon_error.back(), worldmodel::Settings{}.max_prediction_s / 2);
  EXPECT_LT(p_med, 0.005);  // it was 242 mm with the maximum horizon
}
