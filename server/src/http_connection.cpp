#include "http_connection.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace cspace::server {
namespace {

thread_local int current_socket = -1;

int Milliseconds(time_t sec, time_t usec) { return static_cast<int>(sec * 1000 + usec / 1000); }

// poll() for one event, restarted on EINTR: >0 ready, 0 timed out, <0 error.
int WaitFor(int fd, short events, int timeout_ms) {
  pollfd p{fd, events, 0};
  for (;;) {
    const int r = ::poll(&p, 1, timeout_ms);
    if (r >= 0 || errno != EINTR) return r;
  }
}

// A connected socket with httplib's timeouts and a read buffer (httplib reads
// request lines a byte at a time). Writable means the socket takes bytes
// within the write timeout: nothing asks whether the peer still sends.
class SocketStream final : public httplib::Stream {
 public:
  SocketStream(int fd, int read_ms, int write_ms)
      : fd_(fd), read_ms_(read_ms), write_ms_(write_ms) {}

  bool is_readable() const override { return begin_ < end_ || WaitFor(fd_, POLLIN, read_ms_) > 0; }
  bool is_writable() const override { return WaitFor(fd_, POLLOUT, write_ms_) > 0; }
  bool has_buffered() const { return begin_ < end_; }

  ssize_t read(char* ptr, size_t size) override {
    if (begin_ == end_) {
      if (size >= sizeof buffer_) return Receive(ptr, size);
      const ssize_t n = Receive(buffer_, sizeof buffer_);
      if (n <= 0) return n;
      begin_ = 0;
      end_ = static_cast<size_t>(n);
    }
    const size_t n = std::min(size, end_ - begin_);
    std::memcpy(ptr, buffer_ + begin_, n);
    begin_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    for (;;) {
      const ssize_t n = ::send(fd_, ptr, size, MSG_NOSIGNAL);
      if (n >= 0 || errno != EINTR) return n;
    }
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { Get(true, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { Get(false, ip, port); }
  socket_t socket() const override { return fd_; }

 private:
  void Get(bool peer, std::string& ip, int& port) const {
    if (const auto end = SocketEndOf(fd_, peer)) {
      ip = end->ip;
      port = end->port;
    }
  }
  ssize_t Receive(char* ptr, size_t size) {
    if (WaitFor(fd_, POLLIN, read_ms_) <= 0) return -1;
    for (;;) {
      const ssize_t n = ::recv(fd_, ptr, size, 0);
      if (n >= 0 || errno != EINTR) return n;
    }
  }

  const int fd_;
  const int read_ms_, write_ms_;
  char buffer_[4096];
  size_t begin_ = 0, end_ = 0;
};

}  // namespace

std::optional<SocketEnd> SocketEndOf(int fd, bool peer) {
  sockaddr_storage a{};
  socklen_t len = sizeof a;
  auto* sa = reinterpret_cast<sockaddr*>(&a);
  if ((peer ? ::getpeername(fd, sa, &len) : ::getsockname(fd, sa, &len)) != 0) return std::nullopt;
  char host[INET6_ADDRSTRLEN] = {};
  SocketEnd end;
  if (a.ss_family == AF_INET) {
    const auto* a4 = reinterpret_cast<const sockaddr_in*>(&a);
    inet_ntop(AF_INET, &a4->sin_addr, host, sizeof host);
    end.port = ntohs(a4->sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto* a6 = reinterpret_cast<const sockaddr_in6*>(&a);
    inet_ntop(AF_INET6, &a6->sin6_addr, host, sizeof host);
    end.port = ntohs(a6->sin6_port);
  } else {
    return std::nullopt;
  }
  end.ip = host;
  return end;
}

int HttpConnections::CurrentSocket() { return current_socket; }

bool HttpConnections::process_and_close_socket(socket_t sock) {
  SocketStream strm(sock, Milliseconds(read_timeout_sec_, read_timeout_usec_),
                    Milliseconds(write_timeout_sec_, write_timeout_usec_));
  // Waits for the next request in slices, so a stopping server is not held
  // up by idle keep-alive connections.
  auto next_request = [&] {
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::seconds(keep_alive_timeout_sec_);
    while (svr_sock_ != INVALID_SOCKET) {
      if (strm.has_buffered() || WaitFor(sock, POLLIN, 100) != 0) return true;
      if (std::chrono::steady_clock::now() > until) return false;
    }
    return false;
  };
  bool ok = false;
  current_socket = sock;
  for (size_t left = keep_alive_max_count_; left > 0 && next_request(); --left) {
    bool connection_closed = false;
    ok = process_request(strm, left == 1, connection_closed, nullptr);
    if (!ok || connection_closed) break;
  }
  current_socket = -1;
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace cspace::server
