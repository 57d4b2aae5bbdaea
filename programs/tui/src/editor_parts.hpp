// Private to programs/tui/src: what the Editor's source files share. The class is one
// (setplay/tui/editor.hpp); its members are defined by concern: editor.cpp (the buffer, the
// selection, running edits), editor_commands.cpp (the inspector and the edits it and
// the keys start), editor_input.cpp (keys and mouse, mode by mode), editor_files.cpp
// (saving and its conflict, the file on disk, $EDITOR, the library), editor_preview.cpp
// (the preview, the live run, the clock); drawing is screen.cpp's.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "setplay/core/model.hpp"

namespace setplay::tui {

// "receiver", or "#7" for an explicit player: the labels render's figures use (screen.cpp).
std::string player_label(const PlayerRef& ref);

// Why a text is refused as binary (a NUL byte, bytes that are not UTF-8), or nothing
// (editor_files.cpp).
std::optional<std::string> binary_reason(std::string_view text);

// A reference to the role `role`, as the prompts take a participant (editor_commands.cpp).
PlayerRef role_ref(const std::string& role);

}  // namespace setplay::tui
