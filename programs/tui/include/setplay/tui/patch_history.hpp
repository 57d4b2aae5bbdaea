// Undo and redo over text patches, for both terminal editors (Editor, FormationEditor):
// each step is the patch an edit applied and its inverse, so undo gives the text back
// byte for byte. The history only keeps the patches; the editor applies what it returns
// to its current text (and re-reads it as it would after any edit).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "setplay/core/edit.hpp"

namespace setplay::tui {

class PatchHistory {
 public:
  // An edit made: `forward` took the text to the new one, `backward` takes it back.
  // Whatever was undone before can no longer be redone.
  void record(edit::Patch forward, edit::Patch backward) {
    undo_.push_back({std::move(forward), std::move(backward)});
    redo_.clear();
  }
  // The patch to apply to the current text to undo the last edit (it becomes redoable);
  // nullopt when there is nothing to undo.
  std::optional<edit::Patch> undo() { return step(undo_, redo_, &Step::backward); }
  // The patch to apply to redo the last undone edit; nullopt when there is none.
  std::optional<edit::Patch> redo() { return step(redo_, undo_, &Step::forward); }
  void clear() {
    undo_.clear();
    redo_.clear();
  }
  std::size_t undo_depth() const { return undo_.size(); }
  std::size_t redo_depth() const { return redo_.size(); }

 private:
  struct Step {
    edit::Patch forward, backward;
  };
  static std::optional<edit::Patch> step(std::vector<Step>& from, std::vector<Step>& to, edit::Patch Step::* which) {
    if (from.empty()) return std::nullopt;
    to.push_back(std::move(from.back()));
    from.pop_back();
    return to.back().*which;
  }
  std::vector<Step> undo_, redo_;
};

}  // namespace setplay::tui
