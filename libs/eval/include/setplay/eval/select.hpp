// Whether a setplay applies in a situation: its step-0 condition holds there
// (setplay select, docs/eval.md).
#pragma once

#include <string>

#include "setplay/preview/preview.hpp"
#include "setplay/eval/cases.hpp"
#include "setplay/core/model.hpp"

namespace setplay::eval {

struct Applicability {
  bool applies = false;
  bool judged = true;  // false: the condition could not be decided there (then !applies)
  std::string why;     // for people: the condition's value, or what could not be judged
};

// On the scenario's world at cycle 0: our players and the opponents where it puts them,
// the roles given as the initiator would give them, the scenario's play mode.
// Under `semantics`: its conditions, and its staffing (fcportugal: the ball owner's).
Applicability applies_in_scenario(const Setplay& setplay, const preview::Scenario& scenario,
                                  exec::SemanticsKind semantics = exec::SemanticsKind::thesis);

// On features alone: the ball at the centre of its bands and the play mode. Conditions
// about players cannot be judged there: an `and` is false when a part that can be judged
// is false; a condition whose value depends on such a part is not judged, and the setplay
// is not taken as applying (a coach reads "cannot be judged", not "applies").
Applicability applies_in_situation(const Setplay& setplay, const FieldProfile& profile, const Features& situation);

}  // namespace setplay::eval
