#pragma once
// Runs a program as a child process without a shell (arguments reach it exactly as given, however
// hostile) and returns its exit status and its output (stdout and stderr together).

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace ptdoe::testing {

struct ProcessResult {
  int status = -1;  // exit status; 128 + signal when killed by one
  std::string output;
};

inline ProcessResult run_program(const std::vector<std::string>& arguments, const std::filesystem::path& working_directory = {}) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!working_directory.empty()) posix_spawn_file_actions_addchdir_np(&actions, working_directory.c_str());
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  std::vector<std::string> args = arguments;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  ProcessResult result;
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    result.output = "cannot start " + arguments.front();
    return result;
  }
  char buffer[65536];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) != 0;) {
    if (n > 0) result.output.append(buffer, static_cast<std::size_t>(n));
    else if (errno != EINTR) break;
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

// The doe executable under test with the given arguments.
inline ProcessResult run_doe(std::vector<std::string> arguments, const std::filesystem::path& working_directory = {}) {
  arguments.insert(arguments.begin(), PTDOE_DOE_EXE);
  return run_program(arguments, working_directory);
}

}  // namespace ptdoe::testing
