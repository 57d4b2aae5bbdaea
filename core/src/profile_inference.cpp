// infer_profile: which league a file's coordinates belong to. A Middle-Size play lives
// within 9 x 6 m of the centre; a 2D play uses the 105 x 68 m pitch.
#include <algorithm>
#include <cmath>

#include "model_walk.hpp"
#include "setplay/setplay.hpp"

namespace setplay {

const FieldProfile& infer_profile(const Document& document) {
  double far_x = 0, far_y = 0;
  bool any = false;
  for (const Setplay& setplay : document.setplays) {
    walk::regions(setplay, [&](const Region& region) {
      walk::literal_points(region, [&](double x, double y) {
        any = true;
        far_x = std::max(far_x, std::abs(x));
        far_y = std::max(far_y, std::abs(y));
      });
    });
  }
  if (!any) return default_profile();
  const FieldProfile* best = nullptr;
  for (const FieldProfile& profile : field_profiles()) {
    const double margin = profile.length / 10;
    const bool holds = far_x <= profile.length / 2 + margin && far_y <= profile.width / 2 + margin;
    if (holds && (best == nullptr || profile.length < best->length)) best = &profile;
  }
  return best != nullptr ? *best : default_profile();
}

}  // namespace setplay
