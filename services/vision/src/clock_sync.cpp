#include "tiki/vision/clock_sync.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tiki::vision {

namespace {

double median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

void ClockSync::restart(double s, double d) {
  started_ = true;
  s_origin_ = s;
  bins_.clear();
  slope_ = 0;
  aside_sign_ = 0;
  add(s, d);
}

void ClockSync::update(double t_sent, double t_received) {
  const double s = t_sent, d = t_received - t_sent;
  if (!started_) {
    restart(s, d);
    return;
  }
  const double e = d - model_d(s);
  if (std::abs(e) > kJump) {
    const int sign = e > 0 ? 1 : -1;
    if (sign != aside_sign_) {
      aside_sign_ = sign;
      aside_since_ = s;
    }
    set_aside_++;
    // Going on for a while: the sender's clock jumped (one late packet is only set aside).
    if (std::abs(s - aside_since_) >= kConfirm) {
      resyncs_++;
      restart(s, d);
    }
    return;
  }
  aside_sign_ = 0;
  add(s, d);
}

void ClockSync::add(double s, double d) {
  s_newest_ = s;
  const auto key = static_cast<std::int64_t>(std::floor((s - s_origin_) / kBin));
  auto it = std::find_if(bins_.rbegin(), bins_.rend(), [&](const Bin& b) { return b.key <= key; });
  if (it != bins_.rend() && it->key == key) {
    if (d < it->d) *it = {key, s, d};
  } else if (bins_.empty() || key > bins_.back().key) {
    bins_.push_back({key, s, d});
    if (bins_.size() > kBins) bins_.pop_front();
  } else {
    return;  // older than the window
  }
  fit();
}

void ClockSync::fit() {
  s_ref_ = bins_.back().s;
  std::vector<double> v;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    for (std::size_t j = i + 1; j < bins_.size(); ++j) {
      const double ds = bins_[j].s - bins_[i].s;
      if (ds >= kBin) v.push_back((bins_[j].d - bins_[i].d) / ds);
    }
  }
  if (!v.empty()) slope_ = std::clamp(median(v), kMinRate - 1, kMaxRate - 1);
  v.clear();
  for (const Bin& b : bins_) v.push_back(b.d - slope_ * (b.s - s_ref_));
  d_ref_ = median(v);
  synced_ = std::abs(d_ref_) <= kSynced && std::abs(slope_) <= 1e-3;
}

double ClockSync::to_host(double t_sender) const {
  return synced_ ? t_sender : t_sender + model_d(t_sender);
}

ClockSync::Mapped ClockSync::map(double t_capture, double t_sent, double t_received) const {
  double sent = to_host(t_sent);
  // Never after its arrival, never absurdly before it (a jump not yet confirmed).
  if (sent > t_received || t_received - sent > kMaxLatency) sent = t_received;
  return {sent - (t_sent - t_capture) * rate(), sent};
}

double ClockSync::offset() const { return synced_ ? 0.0 : model_d(s_newest_); }

}  // namespace tiki::vision
