// The editor's files: saving (with the checks for a file changed or deleted meanwhile,
// and the conflict's choices), the watch of the file on disk, the text handed to $EDITOR
// and taken back, and the library mode's folder of setplays (open, new, duplicate,
// delete).
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "editor_parts.hpp"
#include "setplay/tui/editor.hpp"

namespace setplay::tui {
namespace {

std::string file_stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

// ------------------------------------------------------------------- files
// Binary input is refused before it reaches the screen: a NUL byte or bytes that are
// not UTF-8.
std::optional<std::string> binary_reason(std::string_view text) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string_view::npos) return "binary file (NUL byte at offset " + std::to_string(nul) + ")";
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t at = pos;
    if (decode_utf8(text, pos) == U'\uFFFD' && text.compare(at, 3, "\xEF\xBF\xBD") != 0)
      return "not UTF-8 text (byte " + std::to_string(at) + ")";
  }
  return std::nullopt;
}

void Editor::save() {
  if (path_.empty()) return;
  DiskFile::SaveCheck found = disk_.before_save(path_);
  if (std::holds_alternative<DiskFile::Clear>(found)) {
    write_now(path_);
  } else if (std::holds_alternative<DiskFile::Deleted>(found)) {
    mode_ = Mode::confirm_recreate;
    redraw_ = true;
  } else if (auto* failed = std::get_if<DiskFile::Unreadable>(&found)) {
    message_ = "save: " + failed->message;
    message_is_error_ = true;
  } else {
    conflict_disk_ = std::move(std::get<DiskFile::Conflict>(found).disk);
    mode_ = Mode::conflict;
  }
}

void Editor::write_now(const std::string& path) {
  if (const Result<void> written = host_.write_file(path, text_); !written) {
    message_ = "save: " + written.error().message;
    message_is_error_ = true;
    return;
  }
  if (path == path_) disk_.holds(path_, text_);
  message_ = "saved " + path;
  message_is_error_ = false;
  redraw_ = true;
}

void Editor::reload_from_disk(const std::string& disk) {
  if (disk != text_) {
    const edit::Patch whole{0, static_cast<std::uint32_t>(text_.size()), disk};
    record_patch(whole, edit::inverse(text_, whole));
  }
  disk_.holds(path_, disk);
}

void Editor::check_disk() {
  if (path_.empty() || mode_ == Mode::library) return;
  DiskFile::Look seen = disk_.look(path_);
  if (std::holds_alternative<std::monostate>(seen)) return;
  redraw_ = true;
  if (std::holds_alternative<DiskFile::Gone>(seen)) {
    message_ = path_ + " is gone from disk; s asks before writing it again";
    message_is_error_ = true;
    return;
  }
  const std::string& disk = std::get<DiskFile::Changed>(seen).disk;
  if (!dirty() && !binary_reason(disk)) {
    reload_from_disk(disk);
    message_ = "reloaded: " + path_ + " changed on disk";
    message_is_error_ = false;
  } else {
    disk_.set_changed();
    message_ = path_ + " changed on disk; s shows the difference";
    message_is_error_ = true;
  }
}

void Editor::open_external_editor() {
  const std::string name = path_.empty() ? "setplay.setplay" : std::filesystem::path(path_).filename().string();
  auto edited = host_.edit_externally(text_, name);
  redraw_ = true;
  if (!edited) {
    message_ = "$EDITOR: " + edited.error().message;
    message_is_error_ = true;
    return;
  }
  if (*edited == text_) {
    message_ = "$EDITOR: no change";
    message_is_error_ = false;
    return;
  }
  const edit::Patch whole{0, static_cast<std::uint32_t>(text_.size()), *edited};
  record_patch(whole, edit::inverse(text_, whole));
  const std::size_t errors = static_cast<std::size_t>(
      std::count_if(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
  message_ = "$EDITOR: text taken back, " + std::to_string(errors) + " error(s), " +
             std::to_string(diagnostics_.size() - errors) + " warning(s)";
  message_is_error_ = errors != 0;
}

void Editor::handle_conflict(const Key& key) {
  if (key.kind != KeyKind::character) {
    if (key.kind == KeyKind::escape) mode_ = Mode::normal, message_ = "not saved";
    return;
  }
  switch (key.ch) {
    case U'r':
      reload_from_disk(conflict_disk_);
      mode_ = Mode::normal;
      message_ = "reloaded from disk (u takes your version back)";
      break;
    case U'o':
      mode_ = Mode::normal;
      write_now(path_);
      break;
    case U'c': {
      mode_ = Mode::normal;
      const std::filesystem::path original(path_);
      std::string copy;
      for (int n = 1; n < 1000; ++n) {
        const std::string suffix = n == 1 ? "-copy" : "-copy" + std::to_string(n);
        copy = (original.parent_path() / (original.stem().string() + suffix + ".setplay")).string();
        if (!host_.exists(copy)) break;
      }
      write_now(copy);
      if (!message_is_error_) {
        // The buffer now stands for the disk's file again, so the copy holds the edits.
        message_ = "saved a copy as " + copy + "; the buffer still has your edits";
        disk_.set_changed();
      }
      break;
    }
    default:
      mode_ = Mode::normal;
      message_ = "not saved";
  }
}

// ------------------------------------------------------------------- library
std::string Editor::library_path(const std::string& name) const {
  return (std::filesystem::path(library_dir_) / name).string();
}

void Editor::refresh_library() {
  library_files_ = host_.list_setplays(library_dir_);
  if (library_selected_ >= library_files_.size()) library_selected_ = library_files_.empty() ? 0 : library_files_.size() - 1;
}

void Editor::handle_library(const Key& key) {
  const auto valid_name = [](const std::string& name) {
    if (name.empty() || name.size() > 100) return false;
    return std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
  };
  const auto create = [this, valid_name](const std::string& name, const std::string& text) {
    if (!valid_name(name)) {
      message_ = "`" + name + "`: a library name is letters, digits, _ and - only";
      message_is_error_ = true;
      return;
    }
    const std::string path = library_path(name + ".setplay");
    if (host_.exists(path)) {
      message_ = name + ".setplay exists already";
      message_is_error_ = true;
      return;
    }
    if (const Result<void> written = host_.write_file(path, text); !written) {
      message_ = written.error().message;
      message_is_error_ = true;
      return;
    }
    refresh_library();
    library_selected_ = static_cast<std::size_t>(std::find(library_files_.begin(), library_files_.end(), name + ".setplay") - library_files_.begin());
    message_ = "created " + name + ".setplay";
    message_is_error_ = false;
  };
  if (key.kind == KeyKind::up && library_selected_ > 0) --library_selected_;
  else if (key.kind == KeyKind::down && library_selected_ + 1 < library_files_.size()) ++library_selected_;
  else if (key.kind == KeyKind::enter && library_selected_ < library_files_.size()) {
    if (const auto opened = load_file(library_path(library_files_[library_selected_])); !opened) {
      message_ = opened.error().message;
      message_is_error_ = true;
    }
  } else if (key.kind == KeyKind::character) {
    switch (key.ch) {
      case U'q': case ctrl('c'): quit_ = true; break;
      case U'n':
        prompt("new setplay from the template: name", "", [create](const std::string& name) {
          create(name, edit::new_setplay_text(name));
        });
        break;
      case U'c':
        if (library_selected_ < library_files_.size()) {
          const std::string source = library_files_[library_selected_];
          prompt("duplicate " + source + " as", file_stem(source) + "-copy", [this, create, source](const std::string& name) {
            auto text = host_.read_file(library_path(source));
            if (!text) {
              message_ = text.error().message;
              message_is_error_ = true;
              return;
            }
            create(name, *text);
          });
        }
        break;
      case U'D':
        if (library_selected_ < library_files_.size()) {
          pending_delete_ = library_files_[library_selected_];
          mode_ = Mode::confirm_delete;
        }
        break;
      default: break;
    }
  }
}

}  // namespace setplay::tui
