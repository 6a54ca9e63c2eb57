#pragma once
// httplib's server with our own connection loop and socket stream. Three
// reasons, all about what a client sees:
//  - A client that half-closes after its request (shutdown(SHUT_WR), as
//    `nc -N` or a pipelined batch job does) must still get its answer.
//    httplib 0.11's stream calls a socket whose peer sent FIN dead and drops
//    the answer; this stream writes as long as the socket takes bytes.
//  - A handler learns its connection's socket (CurrentSocket), so the
//    disconnect watcher need not search /proc/self/fd by address.
//  - Idle connections hold no thread, and a few busy workers serve many
//    connections in the order their requests arrive (HttpConnections).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <httplib.h>

namespace cspace::server {

// One end of a connected TCP socket: the peer's (peer = true) or ours.
// nullopt for anything else (a listening socket, files, pipes).
struct SocketEnd {
  std::string ip;
  int port = -1;
};
std::optional<SocketEnd> SocketEndOf(int fd, bool peer);

// Connections are served by a few worker threads over one epoll set, not a
// thread each: a connection waits for its next request parked in the set,
// and the worker that takes it up serves that request (and any pipelined
// behind it), then parks it again. Under a steady load of short requests a
// worker goes from one connection's request to the next without sleeping,
// in the order they became ready. A supervisor starts another worker
// (up to SetMaxWorkers) whenever all are busy and none took up a request
// for 5 ms (long computations, slow clients), so cheap requests never wait
// long behind expensive ones; workers beyond the first few end after a
// minute without work. Connections idle past the keep-alive timeout are
// closed.
class HttpConnections : public httplib::Server {
 public:
  HttpConnections();
  ~HttpConnections() override;

  // The socket of the connection whose request this thread is handling; -1
  // outside a handler.
  static int CurrentSocket();

  // At most this many requests are served at once (default 4096).
  void SetMaxWorkers(int n);
  // Ends the workers once their requests are answered and closes every
  // connection; for after listen returns (stop). The destructor calls it.
  void StopWorkers();

 private:
  struct Workers;

  // Hands an accepted connection to the workers. Overrides httplib's own
  // loop (a private virtual), run on the accepting thread.
  bool process_and_close_socket(socket_t sock) override;
  void Spawn();
  void Supervise();
  void Work();
  void Serve(std::uint64_t id);

  std::unique_ptr<Workers> workers_;
};

}  // namespace cspace::server
