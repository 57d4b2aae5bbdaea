// Shared by exec's tests: a setplay from text, its errors as test failures.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "setplay/core/setplay.hpp"

namespace setplay::exec {

inline Setplay parse_one(const std::string& text) {
  ParseResult result = parse(text);
  for (const Diagnostic& d : result.diagnostics)
    if (d.severity == Severity::error) ADD_FAILURE() << d.code << ": " << d.message;
  return result.document.setplays.empty() ? Setplay{} : result.document.setplays.front();
}

}  // namespace setplay::exec
