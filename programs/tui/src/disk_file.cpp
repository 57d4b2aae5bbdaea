// The terminal editors' file on disk (DiskFile, setplay/tui/editor.hpp): the save rule
// and the watch that the setplay and the formation editor share.
#include "setplay/tui/editor.hpp"

namespace setplay::tui {

void DiskFile::holds(const std::string& path, std::string text) {
  text_ = std::move(text);
  stamp_ = host_.stamp(path);
  changed_ = false;
}

DiskFile::SaveCheck DiskFile::before_save(const std::string& path) const {
  // The file was there when it was opened: deleted meanwhile, writing it again is the
  // user's choice, asked first (issue 23).
  if (!host_.exists(path)) return Deleted{};
  auto disk = host_.read_file(path);
  if (!disk) return Unreadable{disk.error().message};
  if (*disk != text_) return Conflict{std::move(*disk)};
  return Clear{};
}

bool DiskFile::due(double period) {
  const double now = host_.now_seconds();
  if (now - last_look_ < period) return false;
  last_look_ = now;
  return true;
}

DiskFile::Look DiskFile::look(const std::string& path) {
  const auto now = host_.stamp(path);
  if (now == stamp_) return {};
  stamp_ = now;
  if (!now) return Gone{};
  auto disk = host_.read_file(path);
  if (!disk) return Gone{};
  if (*disk == text_) return {};
  return Changed{std::move(*disk)};
}

}  // namespace setplay::tui
