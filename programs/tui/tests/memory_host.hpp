// A Host whose files live in a map and whose clock is a number: for tests and
// benchmarks that drive the editor without a disk or a terminal.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "setplay/tui/editor.hpp"

namespace setplay::tui {

// Files in a map; a write bumps the stamp as a real file's mtime would.
class MemoryHost : public Host {
 public:
  std::map<std::string, std::string> files;
  std::map<std::string, std::int64_t> versions;
  std::optional<std::string> editor_result;
  double clock = 0;
  int writes = 0;

  Result<std::string> read_file(const std::string& path) override {
    auto found = files.find(path);
    if (found == files.end()) return Failure{path + ": cannot open: No such file or directory", path};
    return found->second;
  }
  Result<void> write_file(const std::string& path, std::string_view text) override {
    files[path] = std::string(text);
    ++versions[path];
    ++writes;
    return {};
  }
  Result<void> remove_file(const std::string& path) override {
    if (files.erase(path) == 1) return {};
    return Failure{path + ": No such file or directory", path};
  }
  std::optional<FileStamp> stamp(const std::string& path) override {
    if (!files.count(path)) return std::nullopt;
    return FileStamp{versions[path], files[path].size(), 1};
  }
  bool exists(const std::string& path) override { return files.count(path) != 0; }
  bool is_directory(const std::string& path) override { return !list_setplays(path).empty() || path == "empty"; }
  std::vector<std::string> list_setplays(const std::string& dir) override {
    std::vector<std::string> names;
    for (const auto& [path, text] : files)
      if (path.rfind(dir + "/", 0) == 0 && (path.ends_with(".setplay") || path.ends_with(".strategy.json")))
        names.push_back(path.substr(dir.size() + 1));
    return names;
  }
  ProfileChoice choose_profile(const ParseResult& parsed, const std::string&, const std::string& option) override {
    if (!option.empty()) return {option, "option"};
    return {std::string(infer_profile(parsed.document).name), "coordinates"};
  }
  Result<std::string> edit_externally(const std::string& text, const std::string&) override {
    if (!editor_result) return Failure{"no editor", {}};
    (void)text;
    return *editor_result;
  }
  double now_seconds() override { return clock; }
};

}  // namespace setplay::tui
