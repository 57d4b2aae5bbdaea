// The routes' failure: a status code, a message for people and optional extra fields,
// turned into the {"error": ...} envelope by the exception handler. A core Failure
// (setplay/support/result.hpp) becomes one at the route that meets it.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "setplay/support/result.hpp"

namespace setplay::server {

struct ApiError : std::runtime_error {
  ApiError(int status_code, const std::string& message, nlohmann::json extra_fields = nlohmann::json::object())
      : std::runtime_error(message), status(status_code), extra(std::move(extra_fields)) {}
  // A decoding Failure: "PREFIX WHERE: MESSAGE" (without a prefix "WHERE: MESSAGE", or
  // the message alone when it is about no field), with "path": POINTER_PREFIX WHERE.
  ApiError(int status_code, const Failure& failure, const std::string& pointer_prefix = "",
           const std::string& message_prefix = "")
      : ApiError(status_code,
                 message_prefix.empty() && failure.where.empty()
                     ? failure.message
                     : message_prefix + failure.where + ": " + failure.message,
                 {{"path", pointer_prefix + failure.where}}) {}
  int status;
  nlohmann::json extra;  // merged into the envelope: "etag", "path", "diagnostics", ...
};

}  // namespace setplay::server
