#include "ptdoe/reports/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

extern char** environ;

namespace ptdoe::reports {

std::string gnuplot_literal(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\'') out += "'.\"'\".'";  // close, a double-quoted quote, reopen
    else if (byte < 0x20 || byte == 0x7f) out += ' ';
    else out += c;
  }
  return out + "'";
}

int run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& working_directory,
                const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // The child changes into the report folder itself; no shell sees the folder's name.
  posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str());
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const std::string log_path = std::filesystem::absolute(log).string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string program = "gnuplot";
  std::string argument = std::filesystem::absolute(script).string();
  std::vector<char*> argv = {program.data(), argument.data(), nullptr};
  pid_t pid = -1;
  const int started = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) {
    throw std::runtime_error(fmt::format("cannot start gnuplot ({}); scripts/dependencies.sh installs gnuplot-nox",
                                         std::strerror(started)));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(fmt::format("waiting for gnuplot: {}", std::strerror(errno)));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string file_slug(std::string_view text) {
  constexpr std::size_t kLongest = 80;
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    const bool plain = (byte >= '0' && byte <= '9') || (byte >= 'a' && byte <= 'z') || (byte >= 'A' && byte <= 'Z');
    out += plain ? c : '_';
  }
  if (out.size() <= kLongest) return out;
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a of the whole label
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return out.substr(0, kLongest - 17) + fmt::format("_{:016x}", hash);
}

}  // namespace ptdoe::reports
