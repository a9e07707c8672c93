// scale_chains: the helper of scripts/scale_chains.sh (compiled by it with g++; not part of the
// CMake build).
//
//   scale_chains urdf N FILE
//       writes chain_urdf(N) (tests/support/chain_urdf.hpp) to FILE.
//   scale_chains run [--timeout S] [--stdout FILE] [--stderr FILE] -- PROGRAM ARGS...
//       runs PROGRAM (fork/execvp, no shell) and prints one line
//         exit=<code> cpu=<user+sys seconds> wall=<seconds> maxrss_kb=<peak resident KiB>
//       from wait4()'s rusage of the child. The child's stdout and stderr go to the given files
//       (default: inherited). After S seconds (default: none) the child is killed with SIGKILL
//       and the line says exit=timeout. The exit status of scale_chains is 0 whenever the child
//       ran, whatever its own status; 2 for bad usage or a failed fork/exec setup.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/chain_urdf.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: scale_chains urdf N FILE\n"
               "       scale_chains run [--timeout S] [--stdout FILE] [--stderr FILE] -- PROGRAM ARGS...\n");
  return 2;
}

int write_urdf(int argc, char** argv) {
  if (argc != 4) return usage();
  const int n = std::atoi(argv[2]);
  if (n < 1) return usage();
  std::ofstream out(argv[3], std::ios::binary);
  out << symdyn::test::chain_urdf(n);
  out.close();
  if (!out) {
    std::fprintf(stderr, "scale_chains: cannot write %s\n", argv[3]);
    return 2;
  }
  return 0;
}

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; }

int run(int argc, char** argv) {
  double timeout = 0;
  std::string out_file, err_file;
  int i = 2;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      ++i;
      break;
    }
    if (i + 1 >= argc) return usage();
    if (a == "--timeout") timeout = std::atof(argv[++i]);
    else if (a == "--stdout") out_file = argv[++i];
    else if (a == "--stderr") err_file = argv[++i];
    else return usage();
  }
  if (i >= argc) return usage();
  std::vector<char*> child_argv(argv + i, argv + argc);
  child_argv.push_back(nullptr);

  auto open_or_fail = [](const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) std::fprintf(stderr, "scale_chains: cannot open %s: %s\n", path.c_str(), std::strerror(errno));
    return fd;
  };
  const int out_fd = out_file.empty() ? -1 : open_or_fail(out_file);
  const int err_fd = err_file.empty() ? -1 : open_or_fail(err_file);
  if ((!out_file.empty() && out_fd < 0) || (!err_file.empty() && err_fd < 0)) return 2;

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::fprintf(stderr, "scale_chains: fork: %s\n", std::strerror(errno));
    return 2;
  }
  if (pid == 0) {
    if (out_fd >= 0) ::dup2(out_fd, 1);
    if (err_fd >= 0) ::dup2(err_fd, 2);
    ::execvp(child_argv[0], child_argv.data());
    std::fprintf(stderr, "scale_chains: cannot run %s: %s\n", child_argv[0], std::strerror(errno));
    ::_exit(127);
  }
  if (out_fd >= 0) ::close(out_fd);
  if (err_fd >= 0) ::close(err_fd);

  int status = 0;
  rusage usage_info{};
  bool timed_out = false;
  for (;;) {
    const pid_t r = ::wait4(pid, &status, timeout > 0 ? WNOHANG : 0, &usage_info);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) {
      std::fprintf(stderr, "scale_chains: wait4: %s\n", std::strerror(errno));
      return 2;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!timed_out && timeout > 0 && elapsed > timeout) {
      ::kill(pid, SIGKILL);
      timed_out = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string exit_text;
  if (timed_out) exit_text = "timeout";
  else if (WIFEXITED(status)) exit_text = std::to_string(WEXITSTATUS(status));
  else exit_text = "signal" + std::to_string(WTERMSIG(status));
  // ru_maxrss is in KiB on Linux.
  std::printf("exit=%s cpu=%.2f wall=%.2f maxrss_kb=%ld\n", exit_text.c_str(),
              seconds(usage_info.ru_utime) + seconds(usage_info.ru_stime), wall, usage_info.ru_maxrss);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string mode = argv[1];
  if (mode == "urdf") return write_urdf(argc, argv);
  if (mode == "run") return run(argc, argv);
  return usage();
}
