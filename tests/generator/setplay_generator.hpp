// Deterministic random setplays for property tests and benchmarks.
// The same seed gives the same model on every run and every machine (own PRNG, no
// std:: distributions). Every model it makes is in the form the parser builds, so that
// parse(print(model)) == model holds for each of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "setplay/core/model.hpp"

namespace setplay::testgen {

struct GeneratorOptions {
  std::size_t min_setplays = 1, max_setplays = 3;  // per document
  std::size_t max_steps = 5;                       // per setplay, at least 1
  std::size_t max_depth = 3;  // nesting of and/or/not, seq, ptRel and arithmetic
  bool with_comments = true;  // `;` comments in every place the parser attaches them
};

// One setplay. Covers, over many seeds, every action kind (extensions and seq too),
// every condition kind (nested and/or/not), every point and region variant (parameters
// and arithmetic), roles and explicit players, parameters of each type, and comments.
Setplay generate_setplay(std::uint64_t seed, const GeneratorOptions& options = {});

// Several setplays plus document-level trailing comments.
Document generate_document(std::uint64_t seed, const GeneratorOptions& options = {});

// A file of many setplays in the canonical printed form, about `approx_bytes` long
// (a little more: whole setplays only), for benchmarks.
std::string generate_setplay_file(std::uint64_t seed, std::size_t approx_bytes);

}  // namespace setplay::testgen
