#pragma once
// Runs a program in a child process, without a shell, and captures its stdout, stderr and
// exit status separately. Header-only; POSIX (fork/execve, pipes, poll).
//
//   const auto r = symdyn_test::run_process({"/path/to/symdyn", "inspect", "model.yaml"});
//   r.exit_code, r.out, r.err
//
// The arguments are passed to execve() as they are: no quoting, no globbing, no PATH search
// for names that contain a '/'. The child's stdin is /dev/null. The caller must be
// single-threaded while run_process() runs (fork() in a threaded process is only safe for
// the async-signal-safe calls the child makes here, which is all it makes).

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace symdyn_test {

struct ProcessResult {
  int exit_code = -1;     // the exit status; 128 + signal number if killed by a signal
  int term_signal = 0;    // the signal that killed the child, or 0
  bool timed_out = false; // killed by run_process() after the timeout
  std::string out;        // everything written to stdout
  std::string err;        // everything written to stderr
};

struct ProcessOptions {
  std::string cwd;          // working directory of the child; empty: the caller's
  double timeout_s = 120;   // the child is killed with SIGKILL after this many seconds
};

namespace detail {

inline void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

[[noreturn]] inline void throw_errno(const std::string& what) {
  throw std::runtime_error("run_process: " + what + ": " + std::strerror(errno));
}

inline bool is_executable_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace detail

// The full path of `name` found on PATH (or `name` itself if it contains a '/' and is an
// executable file); empty if there is none.
inline std::string find_executable(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) return detail::is_executable_file(name) ? name : "";
  const char* path_env = std::getenv("PATH");
  const std::string path = path_env ? path_env : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    std::string dir = path.substr(start, end - start);
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    if (detail::is_executable_file(candidate)) return candidate;
    start = end + 1;
  }
  return {};
}

// Runs argv[0] (looked up on PATH if it has no '/') with the arguments argv[1..] and waits
// for it to finish. Throws std::runtime_error if the program cannot be started.
inline ProcessResult run_process(const std::vector<std::string>& argv,
                                 const ProcessOptions& options = {}) {
  if (argv.empty()) throw std::runtime_error("run_process: empty argv");
  const std::string program = find_executable(argv[0]);
  if (program.empty()) throw std::runtime_error("run_process: no executable '" + argv[0] + "'");

  // Everything the child needs is prepared before fork(): it only calls dup2, chdir, execve,
  // write and _exit.
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  cargv.reserve(args.size() + 1);
  for (std::string& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const std::string cwd = options.cwd;

  int out_pipe[2] = {-1, -1}, err_pipe[2] = {-1, -1}, exec_pipe[2] = {-1, -1};
  auto close_all = [&] {
    for (int* p : {out_pipe, err_pipe, exec_pipe}) {
      detail::close_fd(p[0]);
      detail::close_fd(p[1]);
    }
  };
  if (::pipe2(out_pipe, O_CLOEXEC) != 0 || ::pipe2(err_pipe, O_CLOEXEC) != 0 ||
      ::pipe2(exec_pipe, O_CLOEXEC) != 0) {
    close_all();
    detail::throw_errno("pipe2");
  }
  const int devnull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (devnull < 0) {
    close_all();
    detail::throw_errno("open /dev/null");
  }

  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(devnull);
    close_all();
    detail::throw_errno("fork");
  }
  if (pid == 0) {
    // Child. dup2() clears FD_CLOEXEC on the new descriptors; the originals close on exec.
    int stage = 0;  // 0: dup2, 1: chdir, 2: execve
    if (::dup2(devnull, STDIN_FILENO) < 0 || ::dup2(out_pipe[1], STDOUT_FILENO) < 0 ||
        ::dup2(err_pipe[1], STDERR_FILENO) < 0) {
      stage = 0;
    } else if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) {
      stage = 1;
    } else {
      stage = 2;
      ::execve(program.c_str(), cargv.data(), environ);
    }
    const int report[2] = {stage, errno};
    [[maybe_unused]] const ssize_t n = ::write(exec_pipe[1], report, sizeof report);
    ::_exit(127);
  }

  // Parent.
  ::close(devnull);
  detail::close_fd(out_pipe[1]);
  detail::close_fd(err_pipe[1]);
  detail::close_fd(exec_pipe[1]);

  // Did execve() succeed? The pipe closes on exec (EOF) or carries {stage, errno}.
  int report[2] = {0, 0};
  ssize_t got;
  do {
    got = ::read(exec_pipe[0], report, sizeof report);
  } while (got < 0 && errno == EINTR);
  detail::close_fd(exec_pipe[0]);

  ProcessResult result;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(options.timeout_s * 1000));
  char buf[65536];
  while (out_pipe[0] >= 0 || err_pipe[0] >= 0) {
    pollfd fds[2];
    nfds_t n = 0;
    if (out_pipe[0] >= 0) fds[n++] = {out_pipe[0], POLLIN, 0};
    if (err_pipe[0] >= 0) fds[n++] = {err_pipe[0], POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      ::kill(pid, SIGKILL);
      result.timed_out = true;
      break;
    }
    const int ready = ::poll(fds, n, static_cast<int>(left));
    if (ready < 0) {
      if (errno == EINTR) continue;
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      close_all();
      detail::throw_errno("poll");
    }
    for (nfds_t i = 0; i < n; ++i) {
      if (fds[i].revents == 0) continue;
      int& fd = fds[i].fd == out_pipe[0] ? out_pipe[0] : err_pipe[0];
      std::string& sink = fds[i].fd == out_pipe[0] ? result.out : result.err;
      const ssize_t r = ::read(fd, buf, sizeof buf);
      if (r > 0) {
        sink.append(buf, static_cast<size_t>(r));
      } else if (r == 0 || errno != EINTR) {
        detail::close_fd(fd);
      }
    }
  }
  close_all();

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) detail::throw_errno("waitpid");
  }
  if (got == static_cast<ssize_t>(sizeof report)) {
    static const char* const stages[] = {"dup2", "chdir to '" , "execve '"};
    std::string what = stages[report[0] < 0 || report[0] > 2 ? 0 : report[0]];
    if (report[0] == 1) what += cwd + "'";
    if (report[0] == 2) what += program + "'";
    errno = report[1];
    detail::throw_errno(what);
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.term_signal = WTERMSIG(status);
    result.exit_code = 128 + result.term_signal;
  }
  return result;
}

}  // namespace symdyn_test
