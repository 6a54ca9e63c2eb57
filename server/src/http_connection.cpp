#include "http_connection.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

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

// A connected socket with httplib's timeouts, a read buffer (httplib reads
// request lines a byte at a time) and a write buffer: httplib writes an
// answer's head and its body apart, and they go out in one send (Flush, after
// each request) instead of two. Output still held is sent before the stream
// waits for input, so an interim "100 Continue" reaches a client that waits
// for it. Writable means the socket takes bytes within the write timeout:
// nothing asks whether the peer still sends. Sends and receives are tried
// first and polled for only when the socket would block.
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
    if (out_.size() + size <= kHeld) {
      out_.append(ptr, size);
      return static_cast<ssize_t>(size);
    }
    if (!Flush()) return -1;
    return Send(ptr, size);
  }

  // Sends the output held back; false when the socket failed or timed out.
  bool Flush() {
    size_t sent = 0;
    while (sent < out_.size()) {
      const ssize_t n = Send(out_.data() + sent, out_.size() - sent);
      if (n <= 0) {
        out_.clear();
        return false;
      }
      sent += static_cast<size_t>(n);
    }
    out_.clear();
    return true;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { Get(true, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { Get(false, ip, port); }
  socket_t socket() const override { return fd_; }

 private:
  // httplib asks for both ends on every request; they are looked up once.
  void Get(bool peer, std::string& ip, int& port) const {
    std::optional<SocketEnd>& end = peer ? peer_ : local_;
    if (!end) end = SocketEndOf(fd_, peer);
    if (end) {
      ip = end->ip;
      port = end->port;
    }
  }
  ssize_t Receive(char* ptr, size_t size) {
    if (!Flush()) return -1;
    for (;;) {
      const ssize_t n = ::recv(fd_, ptr, size, MSG_DONTWAIT);
      if (n >= 0) return n;
      if (errno == EINTR) continue;
      if ((errno != EAGAIN && errno != EWOULDBLOCK) || WaitFor(fd_, POLLIN, read_ms_) <= 0) {
        return -1;
      }
    }
  }
  ssize_t Send(const char* ptr, size_t size) {
    for (;;) {
      const ssize_t n = ::send(fd_, ptr, size, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n >= 0) return n;
      if (errno == EINTR) continue;
      if ((errno != EAGAIN && errno != EWOULDBLOCK) || !is_writable()) return -1;
    }
  }

  // Answers up to this size are held and sent whole (most answers; a larger
  // one goes out as its head, then its body).
  static constexpr size_t kHeld = 64 * 1024;
  const int fd_;
  const int read_ms_, write_ms_;
  char buffer_[4096];
  size_t begin_ = 0, end_ = 0;
  std::string out_;
  mutable std::optional<SocketEnd> peer_, local_;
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

namespace {

// httplib's task queue, run where it is called: process_and_close_socket
// only hands the accepted socket to the workers.
class InlineQueue final : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> fn) override { fn(); }
  void shutdown() override {}
};

}  // namespace

struct HttpConnections::Workers {
  using Clock = std::chrono::steady_clock;
  struct Connection {
    int fd = -1;
    std::unique_ptr<SocketStream> stream;
    size_t left = 0;  // requests keep-alive still allows
    // Workers serving it or re-arming it (more than one, briefly, when the
    // next request comes before the one that re-armed it has let go); 0:
    // parked. Only a sole owner closes it, or the sweep a parked one: a
    // worker that would close it while another still owns it leaves that to
    // the last owner (`closing`), so nothing is closed under a worker still
    // re-arming it. Under mu, as are idle_since and closing.
    int owners = 0;
    bool closing = false;
    Clock::time_point idle_since = Clock::now();
    // Written (release) before each re-arming and read (acquire) by the
    // worker that takes the connection up next: what the last one wrote to
    // the stream and `left` happens before it reads them. The kernel's epoll
    // orders them too, but the language (and ThreadSanitizer) knows only this.
    std::atomic<std::uint64_t> handoffs{0};
  };

  // Waits for a parked connection's next request.
  const int epoll_fd = ::epoll_create1(EPOLL_CLOEXEC);
  std::mutex mu;
  std::unordered_map<std::uint64_t, Connection> connections;  // by id, never reused
  std::uint64_t next_id = 1;
  std::condition_variable ended;
  std::size_t live = 0;  // worker threads
  std::size_t max = 4096;
  std::size_t keep = 2;  // the workers that never end
  std::atomic<std::size_t> idle{0};
  std::atomic<std::uint64_t> started{0};  // requests taken up, for the supervisor
  std::atomic<bool> stop{false};
  std::thread supervisor;

  ~Workers() { ::close(epoll_fd); }

  // Arms the connection for its next request (epoll, one shot: one worker
  // takes it); false when that failed. Called under mu, or by an owner
  // (which nothing closes) without it.
  bool Arm(std::uint64_t id, int fd, int op) {
    epoll_event ev{};
    ev.events = EPOLLIN | EPOLLONESHOT;
    ev.data.u64 = id;
    return ::epoll_ctl(epoll_fd, op, fd, &ev) == 0;
  }
  // Under mu.
  void Close(std::uint64_t id) {
    const auto it = connections.find(id);
    if (it == connections.end()) return;
    ::epoll_ctl(epoll_fd, EPOLL_CTL_DEL, it->second.fd, nullptr);
    ::shutdown(it->second.fd, SHUT_RDWR);
    ::close(it->second.fd);
    connections.erase(it);
  }
  // Closes the parked connections idle longer than `timeout`.
  void Sweep(std::chrono::seconds timeout) {
    std::lock_guard lock(mu);
    const auto now = Clock::now();
    std::vector<std::uint64_t> old;
    for (const auto& [id, c] : connections) {
      if (c.owners == 0 && now - c.idle_since > timeout) old.push_back(id);
    }
    for (std::uint64_t id : old) Close(id);
  }
};

HttpConnections::HttpConnections() : workers_(std::make_unique<Workers>()) {
  new_task_queue = [] { return new InlineQueue; };
}

HttpConnections::~HttpConnections() { StopWorkers(); }

void HttpConnections::SetMaxWorkers(int n) {
  std::lock_guard lock(workers_->mu);
  workers_->max = static_cast<std::size_t>(std::max(1, n));
  workers_->keep =
      std::min<std::size_t>(workers_->max, std::max(2u, std::thread::hardware_concurrency()));
}

int HttpConnections::CurrentSocket() { return current_socket; }

// Starts a worker if fewer than the maximum run. Under mu.
void HttpConnections::Spawn() {
  Workers& w = *workers_;
  if (w.stop || w.live >= w.max) return;
  ++w.live;
  ++w.idle;  // counted idle from the start, so a burst starts one, not many
  std::thread([this] { Work(); }).detach();
}

bool HttpConnections::process_and_close_socket(socket_t sock) {
  Workers& w = *workers_;
  std::lock_guard lock(w.mu);
  if (w.stop) {
    ::close(sock);
    return false;
  }
  if (!w.supervisor.joinable()) {
    w.supervisor = std::thread([this] { Supervise(); });
    while (w.live < w.keep) Spawn();
  }
  const std::uint64_t id = w.next_id++;
  Workers::Connection& c = w.connections[id];
  c.fd = sock;
  c.stream =
      std::make_unique<SocketStream>(sock, Milliseconds(read_timeout_sec_, read_timeout_usec_),
                                     Milliseconds(write_timeout_sec_, write_timeout_usec_));
  c.left = keep_alive_max_count_;
  if (!w.Arm(id, sock, EPOLL_CTL_ADD)) w.Close(id);
  return true;
}

// Every 5 ms: when every worker is busy (long computations, slow clients)
// and none has taken up a request since the last look, starts one more, so
// a parked connection's request waits at most about that long for a worker.
// Under a steady load of short requests the few workers there are stay
// busy and take the next request without sleeping. Every 100 ms, closes the
// connections idle past the keep-alive timeout.
void HttpConnections::Supervise() {
  Workers& w = *workers_;
  std::uint64_t seen = w.started;
  for (int tick = 0; !w.stop; ++tick) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const std::uint64_t now = w.started;
    if (w.idle == 0 && now == seen) {
      std::lock_guard lock(w.mu);
      Spawn();
    }
    seen = now;
    if (tick % 20 == 0) w.Sweep(std::chrono::seconds(keep_alive_timeout_sec_));
  }
}

void HttpConnections::Work() {
  Workers& w = *workers_;
  auto idle_from = Workers::Clock::now();
  for (;;) {
    epoll_event ev{};
    const int n = ::epoll_wait(w.epoll_fd, &ev, 1, 100);
    if (w.stop) break;
    if (n <= 0) {
      // A worker beyond the first few ends after a minute without work.
      if (Workers::Clock::now() - idle_from > std::chrono::seconds(60)) {
        std::lock_guard lock(w.mu);
        if (w.live > w.keep) break;
      }
      continue;
    }
    --w.idle;
    ++w.started;
    Serve(ev.data.u64);
    ++w.idle;
    idle_from = Workers::Clock::now();
  }
  std::lock_guard lock(w.mu);
  --w.idle;
  if (--w.live == 0) w.ended.notify_all();
}

// Serves a connection's requests while it has them (pipelined ones are
// already read), then parks it again or closes it. It is re-armed outside
// the lock (a system call there made the two workers queue for it on every
// request): as an owner, nothing closes it meanwhile, and the next worker
// to take it counts itself an owner before this one lets go.
void HttpConnections::Serve(std::uint64_t id) {
  Workers& w = *workers_;
  Workers::Connection* c = nullptr;
  {
    std::lock_guard lock(w.mu);
    const auto it = w.connections.find(id);
    if (it == w.connections.end()) return;  // closed as idle meanwhile
    c = &it->second;
    ++c->owners;
    c->handoffs.load(std::memory_order_acquire);
  }
  current_socket = c->fd;
  bool park = true;  // else close
  for (;;) {
    bool connection_closed = false;
    bool ok = process_request(*c->stream, c->left == 1, connection_closed, nullptr);
    if (!c->stream->Flush()) ok = false;
    --c->left;
    if (!ok || connection_closed || c->left == 0 || svr_sock_ == INVALID_SOCKET) {
      park = false;
      break;
    }
    if (!c->stream->has_buffered()) break;
  }
  current_socket = -1;
  // Once re-armed, another worker may take it up (and then leave it to this
  // one to close); only the lock is needed here after that.
  if (park) {
    c->handoffs.fetch_add(1, std::memory_order_release);
    park = w.Arm(id, c->fd, EPOLL_CTL_MOD);
  }
  std::lock_guard lock(w.mu);
  if (!park || c->closing) {
    if (c->owners > 1) {
      c->closing = true;
      --c->owners;
    } else {
      w.Close(id);
    }
    return;
  }
  c->idle_since = Workers::Clock::now();
  --c->owners;
}

void HttpConnections::StopWorkers() {
  Workers& w = *workers_;
  std::unique_lock lock(w.mu);
  w.stop = true;
  w.ended.wait(lock, [&] { return w.live == 0; });
  std::vector<std::uint64_t> ids;
  for (const auto& [id, c] : w.connections) ids.push_back(id);
  for (std::uint64_t id : ids) w.Close(id);
  lock.unlock();
  if (w.supervisor.joinable()) w.supervisor.join();
}

}  // namespace cspace::server
