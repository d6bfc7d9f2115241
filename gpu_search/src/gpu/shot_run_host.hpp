// The host side of the shot search and the running points, shared by the CPU path and the CUDA
// backend: the input as a plain scene (shot_run_steps.hpp), and the items' output (every ray's
// margin, every point's score) into the API's results.
#pragma once

#include <vector>

#include "shot_run_steps.hpp"
#include "tiki/gpu_search/running_points.hpp"
#include "tiki/gpu_search/shot_search.hpp"

namespace tiki::gpu_search::detail {

// The scenes' arrays live here; scene points into them.
struct HostShot {
  std::vector<shot_run::Opponent> opps;
  shot_run::ShotScene scene{};
};
void make_shot_scene(const ShotInput& in, HostShot& hs);
// The widest run of safe rays, its middle and open angle, from the scene.count margins
// (rays scene.first on).
ShotResult finish_shot(const ShotInput& in, const shot_run::ShotScene& sc, const double* margins);

struct HostRun {
  std::vector<shot_run::Opponent> opps;
  std::vector<shot_run::ZoneGrid> zones;
  shot_run::RunScene scene{};
};
void make_run_scene(const RunInput& in, HostRun& hs);
// Each zone's scores and best point from the scene.points scores, zone after zone.
std::vector<RunZone> finish_run(const shot_run::RunScene& sc, const double* scores);

void to_opponents(const std::vector<RobotState>& theirs, std::vector<shot_run::Opponent>& out);

}  // namespace tiki::gpu_search::detail
