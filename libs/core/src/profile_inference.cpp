// infer_profile: which league a file's coordinates belong to. A Middle-Size play lives
// within 9 x 6 m of the centre; a 2D play uses the 105 x 68 m pitch.
#include <algorithm>
#include <cmath>

#include "model_walk.hpp"
#include "check_stream.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {

namespace {

bool holds(const FieldProfile& profile, double far_x, double far_y) {
  const double margin = profile.length / 10;
  return far_x <= profile.length / 2 + margin && far_y <= profile.width / 2 + margin;
}

}  // namespace

void ProfileInference::add(const Setplay& setplay) {
  walk::regions(setplay, [&](const Region& region) {
    walk::literal_points(region, [&](double x, double y) {
      any_ = true;
      far_x_ = std::max(far_x_, std::abs(x));
      far_y_ = std::max(far_y_, std::abs(y));
    });
  });
}

const FieldProfile& ProfileInference::result() const {
  if (!any_) return default_profile();
  const FieldProfile* best = nullptr;
  for (const FieldProfile& profile : field_profiles())
    if (holds(profile, far_x_, far_y_) && (best == nullptr || profile.length < best->length)) best = &profile;
  return best != nullptr ? *best : default_profile();
}

std::vector<const FieldProfile*> ProfileInference::candidates() const {
  // Points only push the extent out: a profile that does not hold it now never will, and
  // one past every profile's field gives the default.
  std::vector<const FieldProfile*> out{&default_profile()};
  for (const FieldProfile& profile : field_profiles())
    if (&profile != &default_profile() && holds(profile, far_x_, far_y_)) out.push_back(&profile);
  std::stable_sort(out.begin(), out.end(),
                   [](const FieldProfile* a, const FieldProfile* b) { return a->length < b->length; });
  return out;
}

const FieldProfile& infer_profile(const Document& document) {
  ProfileInference inference;
  for (const Setplay& setplay : document.setplays) inference.add(setplay);
  return inference.result();
}

}  // namespace setplay
