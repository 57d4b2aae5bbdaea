// The curses side: the only file that knows ncurses. It turns terminal input into Keys,
// blits the changed cells of each new grid, hands the terminal to $EDITOR, and puts the
// terminal back as it found it on every way out (return, exception, fatal signal).
#include <langinfo.h>
#include <ncursesw/curses.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <clocale>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <filesystem>
#include <new>
#include <ostream>

#include "setplay/tui/editor.hpp"
#include "setplay/tui/tui.hpp"

namespace setplay::tui {
namespace {

// Custom key codes for the Shift-arrow sequences that terminfo entries of tmux and
// screen do not name.
constexpr int kShiftUp = KEY_MAX + 1, kShiftDown = KEY_MAX + 2;

volatile std::sig_atomic_t g_curses_active = 0;

void restore_and_reraise(int signal_number) {
  if (g_curses_active) {
    endwin();
    g_curses_active = 0;
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

class Terminal {
 public:
  Terminal(bool color, bool ascii) : color_wanted_(color), ascii_(ascii) {}
  ~Terminal() { stop(); }

  Result<void> start() {
    if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
      return Failure{"needs a terminal (stdin and stdout are not one)"};
    set_escdelay(25);
    screen_ = newterm(nullptr, stdout, stdin);
    if (!screen_)
      return Failure{"cannot start the terminal (TERM=" + std::string(std::getenv("TERM") ? std::getenv("TERM") : "") + ")"};
    g_curses_active = 1;
    for (int signal_number : {SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV}) std::signal(signal_number, restore_and_reraise);
    raw();
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    curs_set(0);
    mousemask(ALL_MOUSE_EVENTS | REPORT_MOUSE_POSITION, nullptr);
    mouseinterval(0);  // a press and a release stay two events: a drag needs both
    // Button-event tracking: the terminal reports motion while a button is held.
    std::fputs("\033[?1002h", stdout);
    std::fflush(stdout);
    define_key("\033[1;2A", kShiftUp);
    define_key("\033[1;2B", kShiftDown);
    define_key("\033[1;2C", KEY_SRIGHT);
    define_key("\033[1;2D", KEY_SLEFT);
    if (color_wanted_ && has_colors()) {
      start_color();
      use_default_colors();
      color_ = true;
      init_pair(1, COLOR_GREEN, -1);    // field lines
      init_pair(2, COLOR_CYAN, -1);     // our players
      init_pair(3, COLOR_YELLOW, -1);   // lead, arrows
      init_pair(4, COLOR_RED, -1);      // opponents, errors
      init_pair(5, COLOR_WHITE, -1);    // ball
      init_pair(6, COLOR_MAGENTA, -1);  // regions
      init_pair(7, COLOR_BLACK, COLOR_CYAN);  // selection, title, status
      init_pair(8, COLOR_BLACK, COLOR_YELLOW);  // the last edit
    }
    return {};
  }

  void stop() {
    if (!g_curses_active) return;
    std::fputs("\033[?1002l", stdout);
    endwin();
    g_curses_active = 0;
    delscreen(screen_);
    screen_ = nullptr;
  }

  void suspend() {
    def_prog_mode();
    std::fputs("\033[?1002l", stdout);
    endwin();
  }
  void resume() {
    reset_prog_mode();
    std::fputs("\033[?1002h", stdout);
    std::fflush(stdout);
    clearok(curscr, TRUE);
    previous_ = Grid();
  }

  int width() const { return COLS; }
  int height() const { return LINES; }

  void draw(const Grid& grid) {
    if (previous_.width() != grid.width() || previous_.height() != grid.height()) {
      clear();
      previous_ = Grid();
    }
    for (const GridChange& change : diff(previous_, grid))
      for (int x = change.x; x < change.x + change.length; ++x) put(x, change.y, grid.at(x, change.y));
    previous_ = grid;
    wnoutrefresh(stdscr);
    doupdate();
  }

  std::optional<Key> read(int timeout_ms) {
    timeout(timeout_ms);
    wint_t ch = 0;
    const int kind = wget_wch(stdscr, &ch);
    if (kind == ERR) return std::nullopt;
    if (kind == OK) {
      switch (ch) {
        case L'\r': case L'\n': return Key::of(KeyKind::enter);
        case 27: return Key::of(KeyKind::escape);
        case L'\t': return Key::of(KeyKind::tab);
        case 127: case 8: return Key::of(KeyKind::backspace);
        default: return Key::of(static_cast<char32_t>(ch));
      }
    }
    switch (static_cast<int>(ch)) {
      case KEY_UP: return Key::of(KeyKind::up);
      case KEY_DOWN: return Key::of(KeyKind::down);
      case KEY_LEFT: return Key::of(KeyKind::left);
      case KEY_RIGHT: return Key::of(KeyKind::right);
      case KEY_SR: case kShiftUp: return Key::of(KeyKind::up, true);
      case KEY_SF: case kShiftDown: return Key::of(KeyKind::down, true);
      case KEY_SLEFT: return Key::of(KeyKind::left, true);
      case KEY_SRIGHT: return Key::of(KeyKind::right, true);
      case KEY_PPAGE: return Key::of(KeyKind::page_up);
      case KEY_NPAGE: return Key::of(KeyKind::page_down);
      case KEY_HOME: return Key::of(KeyKind::home);
      case KEY_END: return Key::of(KeyKind::end);
      case KEY_ENTER: return Key::of(KeyKind::enter);
      case KEY_BTAB: return Key::of(KeyKind::backtab);
      case KEY_BACKSPACE: return Key::of(KeyKind::backspace);
      case KEY_DC: return Key::of(KeyKind::delete_);
      case KEY_RESIZE: return Key::of(KeyKind::resize);
      case KEY_MOUSE: {
        MEVENT event{};
        if (getmouse(&event) != OK) return std::nullopt;
        MouseKind mouse = MouseKind::drag;
        if (event.bstate & (BUTTON1_PRESSED | BUTTON1_CLICKED)) mouse = MouseKind::press;
        else if (event.bstate & BUTTON1_RELEASED) mouse = MouseKind::release;
        else if (!(event.bstate & REPORT_MOUSE_POSITION)) return std::nullopt;
        return Key::mouse_at(mouse, event.x, event.y);
      }
      default: return std::nullopt;
    }
  }

 private:
  void put(int x, int y, const Cell& cell) {
    wchar_t text[2] = {static_cast<wchar_t>(cell.glyph), 0};
    attr_t attributes = A_NORMAL;
    short pair = 0;
    switch (cell.style) {
      case Style::dim: attributes = A_DIM; break;
      case Style::title: case Style::status: attributes = A_REVERSE; pair = 0; break;
      case Style::focus_frame: attributes = A_BOLD; pair = 2; break;
      case Style::field_line: pair = 1; break;
      case Style::our: pair = 2; attributes = A_BOLD; break;
      case Style::our_lead: pair = 3; attributes = A_BOLD; break;
      case Style::our_selected: attributes = A_REVERSE | A_BOLD; pair = 2; break;
      case Style::opponent: pair = 4; attributes = A_BOLD; break;
      case Style::ball: pair = 5; attributes = A_BOLD; break;
      case Style::region: pair = 6; break;
      case Style::arrow: pair = 3; break;
      case Style::error: pair = 4; attributes = A_BOLD; break;
      case Style::warning: pair = 3; break;
      case Style::selected: attributes = A_REVERSE; break;
      case Style::flash: attributes = A_REVERSE | A_BOLD; pair = 8; break;
      case Style::key: attributes = A_BOLD; break;
      default: break;
    }
    if (!color_) {
      // Without colours the meaning stays in the attributes.
      if (cell.style == Style::flash) attributes = A_REVERSE | A_UNDERLINE;
      pair = 0;
    }
    if (ascii_ && cell.glyph > 0x7e) text[0] = L'?';
    cchar_t out{};
    setcchar(&out, text, attributes, pair, nullptr);
    mvadd_wch(y, x, &out);
  }

  bool color_wanted_, color_ = false, ascii_;
  SCREEN* screen_ = nullptr;
  Grid previous_;
};

// Files, clock and $EDITOR for the real editor; writes and the profile rule come from the CLI.
class PosixHost : public Host {
 public:
  PosixHost(const TuiOptions& options, Terminal* terminal) : options_(options), terminal_(terminal) {}

  Result<std::string> read_file(const std::string& path) override { return options_.read_file(path); }
  Result<void> write_file(const std::string& path, std::string_view text) override {
    return options_.write_atomically(path, text);
  }
  Result<void> remove_file(const std::string& path) override {
    if (::unlink(path.c_str()) == 0) return {};
    return Failure{path + ": " + std::strerror(errno), path};
  }
  std::optional<FileStamp> stamp(const std::string& path) override {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) return std::nullopt;
    return FileStamp{static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1000000000 + info.st_mtim.tv_nsec,
                     static_cast<std::uint64_t>(info.st_size), static_cast<std::uint64_t>(info.st_ino)};
  }
  bool exists(const std::string& path) override {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0;
  }
  bool is_directory(const std::string& path) override {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
  }
  std::vector<std::string> list_setplays(const std::string& dir) override {
    std::vector<std::string> names;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      const bool listed = (name.size() > 8 && name.ends_with(".setplay")) || (name.size() > 14 && name.ends_with(".strategy.json"));
      if (listed && name[0] != '.' && it->is_regular_file(ec)) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  ProfileChoice choose_profile(const ParseResult& parsed, const std::string& path, const std::string& option) override {
    return options_.choose_profile(parsed, path, option);
  }
  Result<std::string> edit_externally(const std::string& text, const std::string& file_name) override {
    const char* editor = std::getenv("VISUAL");
    if (!editor || !*editor) editor = std::getenv("EDITOR");
    if (!editor || !*editor) editor = "vi";
    char folder[] = "/tmp/setplay-tui-XXXXXX";
    if (!::mkdtemp(folder)) return Failure{std::string("cannot make a temporary folder: ") + std::strerror(errno), {}};
    const std::string path = std::string(folder) + "/" + file_name;
    if (Result<void> written = options_.write_atomically(path, text); !written) {
      ::rmdir(folder);
      return written.error();
    }
    if (terminal_) terminal_->suspend();
    const pid_t child = ::fork();
    if (child == 0) {
      // The editor command may carry arguments ("code --wait"): the shell splits it.
      ::execl("/bin/sh", "sh", "-c", (std::string(editor) + " \"$1\"").c_str(), "sh", path.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    if (child > 0)
      while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
      }
    if (terminal_) terminal_->resume();
    Result<std::string> result = [&]() -> Result<std::string> {
      if (child < 0) return Failure{std::string("cannot start ") + editor + ": " + std::strerror(errno), {}};
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return Failure{std::string(editor) + " failed (exit status " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "); the text is unchanged",
                       {}};
      return options_.read_file(path);
    }();
    std::error_code ec;
    std::filesystem::remove_all(folder, ec);
    return result;
  }
  double now_seconds() override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

 private:
  const TuiOptions& options_;
  Terminal* terminal_;
};

}  // namespace

int run_tui(const TuiOptions& options, std::ostream& errors) {
  std::setlocale(LC_ALL, "");
  const bool utf8 = std::strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
  const bool ascii = options.ascii || !utf8;
  const char* no_color = std::getenv("NO_COLOR");
  const bool color = !(no_color && *no_color);

  Terminal terminal(color, ascii);
  PosixHost host(options, &terminal);
  EditorOptions editor_options;
  editor_options.ascii = ascii;
  editor_options.profile_option = options.profile;
  editor_options.semantics = options.semantics;
  Editor editor(host, editor_options);
  // Both messages name what failed (a file's name is in it), as the Host's do.
  try {
    if (const auto opened = editor.open(options.path); !opened) {
      errors << "setplay tui: " << opened.error().message << '\n';
      return 1;
    }
  } catch (const std::bad_alloc&) {
    errors << "setplay tui: out of memory while opening " << options.path << '\n';
    return 1;
  }
  if (const auto started = terminal.start(); !started) {
    errors << "setplay tui: " << started.error().message << '\n';
    return 1;
  }
  try {
    Grid grid;
    while (!editor.quit_requested()) {
      if (grid.width() != terminal.width() || grid.height() != terminal.height() || editor.wants_redraw()) {
        grid.resize(terminal.width(), terminal.height());
        editor.render(grid);
        terminal.draw(grid);
      }
      auto key = terminal.read(editor.timeout_ms());
      if (key) editor.handle(*key);
      editor.tick();
    }
  } catch (const std::bad_alloc&) {
    terminal.stop();
    errors << "setplay tui: out of memory (nothing was saved)\n";
    return 1;
  } catch (const std::exception& failure) {
    terminal.stop();
    errors << "setplay tui: internal error: " << failure.what() << " (nothing was saved)\n";
    return 1;
  }
  terminal.stop();
  return 0;
}

}  // namespace setplay::tui
