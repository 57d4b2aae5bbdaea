// The one error type of the routes: a status code, a message for people and optional
// extra fields, turned into the {"error": ...} envelope by the exception handler.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace setplay::server {

struct ApiError : std::runtime_error {
  ApiError(int status_code, const std::string& message, nlohmann::json extra_fields = nlohmann::json::object())
      : std::runtime_error(message), status(status_code), extra(std::move(extra_fields)) {}
  int status;
  nlohmann::json extra;  // merged into the envelope: "etag", "path", "diagnostics", ...
};

}  // namespace setplay::server
