// A checked preview request, ready to run: what POST /api/preview keeps the request for and
// what POST /api/live runs at once (preview_registry.cpp prepares it).
#pragma once

#include <cstdint>
#include <optional>

#include "setplay/preview/preview.hpp"
#include "setplay/eval/variations.hpp"
#include "setplay/core/model.hpp"

namespace setplay::server {

struct PreparedPreview {
  Setplay setplay;
  preview::Scenario scenario;
  preview::PreviewOptions options;
  // "engine": "rcssserver": trial `trial` of an evaluation of `scenario` with `variations`
  // from base seed `seed`, run for real (real_trial_api.hpp); `scenario` above is then
  // that trial's, as the preview would run it.
  struct Real {
    preview::Scenario scenario;
    eval::Variations variations;
    std::uint64_t seed = 0, trial = 0;
  };
  std::optional<Real> real;
};

}  // namespace setplay::server
