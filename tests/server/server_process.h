#pragma once
// Starts the real cspace-server binary on an ephemeral port for end-to-end
// tests and stops it when destroyed.

#include <sys/types.h>

#include <string>
#include <vector>

namespace cspace::testing {

class ServerProcess {
 public:
  // Runs `binary --port 0 args...` with `env` ("NAME=value") added to its
  // environment, waits for its "listening on" line.
  ServerProcess(const std::string& binary, std::vector<std::string> args,
                std::vector<std::string> env = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int port() const { return port_; }
  bool ok() const { return port_ > 0; }
  // True while the process has not exited.
  bool Alive();
  // Sends sig and reaps the process (SIGKILL after 5 s if it lingers).
  void Stop(int sig);

 private:
  pid_t pid_ = -1;
  int port_ = -1;
};

}  // namespace cspace::testing
