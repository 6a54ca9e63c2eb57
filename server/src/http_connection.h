#pragma once
// httplib's server with our own connection loop and socket stream. Two
// reasons, both about what a client sees:
//  - A client that half-closes after its request (shutdown(SHUT_WR), as
//    `nc -N` or a pipelined batch job does) must still get its answer.
//    httplib 0.11's stream calls a socket whose peer sent FIN dead and drops
//    the answer; this stream writes as long as the socket takes bytes.
//  - A handler learns its connection's socket (CurrentSocket), so the
//    disconnect watcher need not search /proc/self/fd by address.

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

class HttpConnections : public httplib::Server {
 public:
  // The socket of the connection whose request this thread is handling; -1
  // outside a handler.
  static int CurrentSocket();

 private:
  // Serves one accepted connection: requests while keep-alive allows, then
  // shutdown and close. Overrides httplib's own loop (a private virtual).
  bool process_and_close_socket(socket_t sock) override;
};

}  // namespace cspace::server
