#include "server_process.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace cspace::testing {

ServerProcess::ServerProcess(const std::string& binary, std::vector<std::string> args,
                             std::vector<std::string> env) {
  int out[2];
  if (pipe(out) != 0) return;
  std::vector<std::string> argv_s = {binary, "--port", "0"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_ = fork();
  if (pid_ == 0) {
    // The server dies with the test process, even when the test crashes.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    for (std::string& e : env) putenv(e.data());
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  close(out[1]);
  if (pid_ < 0) {
    close(out[0]);
    return;
  }
  // The server prints "... listening on http://HOST:PORT\n" once bound.
  FILE* f = fdopen(out[0], "r");
  char line[512];
  if (f != nullptr && std::fgets(line, sizeof line, f) != nullptr) {
    if (const char* colon = std::strrchr(line, ':')) port_ = std::atoi(colon + 1);
  }
  // Keep reading in the background so the server never blocks on a full pipe.
  std::thread([f] {
    char buf[512];
    while (f != nullptr && std::fgets(buf, sizeof buf, f) != nullptr) {
    }
    if (f != nullptr) std::fclose(f);
  }).detach();
}

ServerProcess::~ServerProcess() { Stop(SIGTERM); }

bool ServerProcess::Alive() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    return false;
  }
  return true;
}

void ServerProcess::Stop(int sig) {
  if (pid_ <= 0) return;
  kill(pid_, sig);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  int status = 0;
  while (waitpid(pid_, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pid_ = -1;
}

}  // namespace cspace::testing
