// A checked preview request, ready to run: what POST /api/preview keeps the request for and
// what POST /api/live runs at once (preview_registry.cpp prepares it).
#pragma once

#include "preview_sim/preview.hpp"
#include "setplay/model.hpp"

namespace setplay::server {

struct PreparedPreview {
  Setplay setplay;
  preview::Scenario scenario;
  preview::PreviewOptions options;
};

}  // namespace setplay::server
