// The processes of real trials: started with their output in a log file, remembered by
// PID until stopped, so that stop_all() (Ctrl-C) reaches every one.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace setplay::eval::rcss {

// Starts `argv` in `cwd` with stdout and stderr to `log`, LD_LIBRARY_PATH given; the PID
// or nullopt (with `error` set) when it could not be started.
std::optional<pid_t> spawn(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                           const std::filesystem::path& log, const std::string& library_path, std::string& error);
// Whether it still runs; once it has ended, its exit status in `status` (waitpid's).
bool running(pid_t pid, int* status = nullptr);
// SIGTERM (or `first`), up to `grace_seconds` for it to end, then SIGKILL; reaped.
void stop(pid_t pid, int first_signal, double grace_seconds);
// "exited with status 1", "killed by signal 11 (Segmentation fault)".
std::string describe_status(int status);

}  // namespace setplay::eval::rcss
