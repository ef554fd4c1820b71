#include "scene/camera_path.hpp"

#include <cmath>
#include <stdexcept>

namespace shadowfit {
namespace {

template <typename T>
T catmullRom(const T& p0, const T& p1, const T& p2, const T& p3, float t) {
  const float t2 = t * t, t3 = t2 * t;
  return 0.5f * ((2.0f * p1) + (-p0 + p2) * t + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * t2 +
                 (-p0 + 3.0f * p1 - 3.0f * p2 + p3) * t3);
}

}  // namespace

CameraPath::CameraPath(std::vector<CameraKey> keys) : keys_(std::move(keys)) {
  for (std::size_t i = 1; i < keys_.size(); ++i)
    if (!(keys_[i].time > keys_[i - 1].time)) throw std::invalid_argument("camera keys must have increasing times");
}

double CameraPath::duration() const { return keys_.empty() ? 0.0 : keys_.back().time; }

CameraPose CameraPath::evaluate(double time) const {
  if (keys_.empty()) return {};
  if (keys_.size() == 1 || duration() <= 0.0) return keys_.front().pose;
  double t = std::fmod(time, duration());
  if (t < 0.0) t += duration();
  std::size_t i = 0;
  while (i + 2 < keys_.size() && keys_[i + 1].time <= t) ++i;
  // Neighbours wrap around the loop; keys_.back() duplicates keys_.front().
  const std::size_t n = keys_.size() - 1;
  const CameraKey& k1 = keys_[i];
  const CameraKey& k2 = keys_[i + 1];
  const CameraKey& k0 = keys_[i == 0 ? n - 1 : i - 1];
  const CameraKey& k3 = keys_[i + 2 <= n ? i + 2 : 1];
  const float f = static_cast<float>((t - k1.time) / (k2.time - k1.time));
  CameraPose pose;
  pose.wsEye = catmullRom(k0.pose.wsEye, k1.pose.wsEye, k2.pose.wsEye, k3.pose.wsEye, f);
  pose.wsTarget = catmullRom(k0.pose.wsTarget, k1.pose.wsTarget, k2.pose.wsTarget, k3.pose.wsTarget, f);
  pose.verticalFov = catmullRom(k0.pose.verticalFov, k1.pose.verticalFov, k2.pose.verticalFov,
                                k3.pose.verticalFov, f);
  return pose;
}

}  // namespace shadowfit
