// Runs a benchmark step in a forked child so that its peak memory (ru_maxrss) is its own.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace texmap::test {

// fn() returns a trivially copyable R with fields `int ok` and `long peak_kb`; the child's result comes back through
// a pipe, ok = 1 only if it arrived, and peak_kb is set from the child's resource usage.
template <class R, class F>
R run_in_child(F fn) {
  int pipefd[2];
  if (pipe(pipefd) != 0) return R{};
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipefd[0]);
    R r = fn();
    r.ok = 1;
    if (write(pipefd[1], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) _exit(1);
    _exit(0);
  }
  close(pipefd[1]);
  R r{};
  if (read(pipefd[0], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) r.ok = 0;
  close(pipefd[0]);
  int st = 0;
  struct rusage ru {};
  wait4(pid, &st, 0, &ru);
  r.peak_kb = ru.ru_maxrss;
  return r;
}

}  // namespace texmap::test
