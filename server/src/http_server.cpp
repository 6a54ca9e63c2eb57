#include "cspace/server/http_server.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <httplib.h>

#include "admission.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/metrics.h"
#include "cspace/server/problem.h"
#include "cspace/server/scene_store.h"
#include "http_connection.h"

namespace cspace::server {

// The scene `make run` starts with, so the web page shows something on a
// fresh machine: walls of a 20 x 12 room with a doorway, a table, an L-shaped
// counter and a pillar.
constexpr const char* kDemoObstacles = R"([
  {"outer": [[0,0],[20,0],[20,0.5],[0,0.5]]},
  {"outer": [[0,11.5],[20,11.5],[20,12],[0,12]]},
  {"outer": [[0,0.5],[0.5,0.5],[0.5,11.5],[0,11.5]]},
  {"outer": [[19.5,0.5],[20,0.5],[20,11.5],[19.5,11.5]]},
  {"outer": [[9.5,0.5],[10.5,0.5],[10.5,5],[9.5,5]]},
  {"outer": [[9.5,7],[10.5,7],[10.5,11.5],[9.5,11.5]]},
  {"outer": [[3,3],[7,3],[7,5],[3,5]]},
  {"outer": [[13,2],[18,2],[18,3.5],[14.5,3.5],[14.5,8],[13,8]]},
  {"outer": [[16,9],[17,9.5],[16.5,10.5],[15.5,10]]}
])";

std::string JsonEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out;
}

// A connected TCP socket's peer address and both ports; nullopt for anything
// else (the listening socket, files, pipes).
struct SocketAddresses {
  std::string peer;
  int peer_port = -1;
  int local_port = -1;
};

std::optional<SocketAddresses> AddressesOf(int fd) {
  const auto peer = SocketEndOf(fd, true);
  const auto local = SocketEndOf(fd, false);
  if (!peer || !local) return std::nullopt;
  return SocketAddresses{peer->ip, peer->port, local->port};
}

// Caps the connections one client address keeps open to the server: every
// 250 ms the accepted sockets are counted per peer address (found through
// /proc/self/fd, as httplib does not expose them), and of an address over
// the cap the connections idle longest (TCP_INFO's last receive) are shut
// down, which ends their httplib workers. Active connections of the same
// address are kept, so a client behind a crowd of idle sockets still gets
// through.
class ConnectionLimiter {
 public:
  explicit ConnectionLimiter(int cap) : cap_(cap) {}
  ~ConnectionLimiter() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void Start(int port) {
    if (cap_ > 0) thread_ = std::thread([this, port] { Loop(port); });
  }

 private:
  void Loop(int port) {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      std::map<std::string, std::vector<std::pair<unsigned, int>>> by_peer;  // (idle ms, fd)
      std::error_code ec;
      for (const auto& d : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
        const int fd = std::atoi(d.path().filename().c_str());
        const auto a = AddressesOf(fd);
        if (!a || a->local_port != port) continue;
        tcp_info info{};
        socklen_t len = sizeof info;
        if (getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &len) != 0) continue;
        by_peer[a->peer].push_back({info.tcpi_last_data_recv, fd});
      }
      for (auto& [peer, conns] : by_peer) {
        if (conns.size() <= static_cast<std::size_t>(cap_)) continue;
        std::sort(conns.begin(), conns.end(), std::greater<>());
        for (std::size_t i = 0; i + cap_ < conns.size(); ++i) {
          const auto again = AddressesOf(conns[i].second);  // still that client's socket?
          if (!again || again->peer != peer || again->local_port != port) continue;
          ::shutdown(conns[i].second, SHUT_RDWR);
        }
      }
    }
  }

  const int cap_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Requests being computed, watched for clients that hang up: once a client's
// socket fails, or the client is gone, the request's cancel flag is set and
// its computation stops at its next deadline check. A FIN alone does not say
// which: the client may have closed, or only half-closed and still be
// waiting. So on a FIN the watcher writes an interim "100 Continue" (HTTP/1.1
// clients must accept unexpected 1xx answers, RFC 9110 15.2): a closed client's
// kernel answers it with a reset, which cancels; a waiting client reads on.
class DisconnectWatcher {
 public:
  struct Entry {
    int fd = -1;
    bool http11 = false;
    bool probed = false;
    std::atomic<bool> cancel{false};
    std::chrono::steady_clock::time_point since = std::chrono::steady_clock::now();
  };

  DisconnectWatcher() : thread_([this] { Loop(); }) {}
  ~DisconnectWatcher() {
    stop_ = true;
    thread_.join();
  }

  // For the request this thread is handling.
  std::list<Entry>::iterator Add(const httplib::Request& req) {
    std::lock_guard lock(mu_);
    entries_.emplace_front();
    Entry& e = entries_.front();
    e.fd = HttpConnections::CurrentSocket();
    e.http11 = req.version == "HTTP/1.1";
    return entries_.begin();
  }
  // After Remove returns the watcher writes nothing more to the socket.
  void Remove(std::list<Entry>::iterator it) {
    std::lock_guard lock(mu_);
    entries_.erase(it);
  }

 private:
  static bool Gone(Entry& e) {
    char c;
    const ssize_t n = recv(e.fd, &c, 1, MSG_PEEK | MSG_DONTWAIT);
    if (n > 0 || (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))) {
      return false;
    }
    if (n < 0 || !e.http11) return true;
    if (!e.probed) {
      e.probed = true;
      static constexpr char kContinue[] = "HTTP/1.1 100 Continue\r\n\r\n";
      return ::send(e.fd, kContinue, sizeof kContinue - 1, MSG_NOSIGNAL | MSG_DONTWAIT) < 0 &&
             errno != EAGAIN && errno != EWOULDBLOCK;
    }
    tcp_info info{};
    socklen_t len = sizeof info;
    return getsockopt(e.fd, IPPROTO_TCP, TCP_INFO, &info, &len) != 0 ||
           info.tcpi_state == TCP_CLOSE;
  }

  void Loop() {
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::lock_guard lock(mu_);
      const auto now = std::chrono::steady_clock::now();
      for (Entry& e : entries_) {
        if (e.cancel || e.fd < 0 || now - e.since < std::chrono::milliseconds(50)) continue;
        if (Gone(e)) e.cancel = true;
      }
    }
  }

  std::mutex mu_;
  std::list<Entry> entries_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// True when a header value holds a control character other than tab.
bool HasControlCharacter(const std::string& v) {
  return std::any_of(v.begin(), v.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return (c < 0x20 && c != '\t') || c == 0x7f;
  });
}

// A browser on another site can send simple requests (text/plain POSTs) to a
// local server without asking first; the page cannot read the answer, but the
// request still runs. Such requests carry Origin (and Sec-Fetch-Site). A
// request is cross-site when its Origin is not the origin it was sent to
// (http:// + Host) nor one of --allow-origin, or when the browser itself says
// cross-site and gives no Origin. Clients that are not browsers send neither.
bool CrossSite(const httplib::Request& req, const std::vector<std::string>& allowed) {
  const std::string origin = req.get_header_value("Origin");
  if (origin.empty()) {
    const std::string site = req.get_header_value("Sec-Fetch-Site");
    return site == "cross-site" || site == "same-site";
  }
  if (origin == "http://" + req.get_header_value("Host")) return false;
  return std::find(allowed.begin(), allowed.end(), origin) == allowed.end();
}

bool Allowed(const std::string& origin, const std::vector<std::string>& allowed) {
  return !origin.empty() && std::find(allowed.begin(), allowed.end(), origin) != allowed.end();
}

std::unique_ptr<SceneStore> OpenStore(const ServerOptions& o, std::string* error) {
  if (o.store.empty()) return SceneStore::Open(o.data_dir, error, o.read_only);
  if (!SceneStore::IsPostgresUri(o.store)) {
    *error = "--store takes a postgresql:// URI, not " + o.store +
             " (for an SQLite file give --data-dir)";
    return nullptr;
  }
  if (o.read_only) {
    *error =
        "--read-only serves an SQLite store; a PostgreSQL role without write grants does it "
        "for --store";
    return nullptr;
  }
  return SceneStore::OpenPostgres(o.store, error);
}

struct HttpServer::Impl {
  ServerOptions options;
  mutable DisconnectWatcher watcher;
  ConnectionLimiter limiter{options.max_connections_per_client};
  mutable Admission admission;
  std::string store_error;  // before store: Open writes it
  std::unique_ptr<SceneStore> store;
  CspaceCache cache;
  mutable Metrics metrics;
  Api api;
  HttpConnections http;
  int listen_fd = -1;

  explicit Impl(ServerOptions o)
      : options(std::move(o)),
        admission(options.compute_slots > 0
                      ? options.compute_slots
                      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
                  options.compute_queue, options.memory_mb << 20),
        store(OpenStore(options, &store_error)),
        cache(options.cache_mb << 20),
        api(options.limits,
            Service{store.get(), &cache, &metrics, options.token, 1000000, &admission}) {}

  // A request turned away before Api sees it.
  void Refuse(httplib::Response& res, const Problem& p) const {
    res.status = p.status();
    res.set_content(p.Body(), "application/problem+json");
    metrics.Record("unmatched", p.status(), 0);
  }

  void Answer(const httplib::Request& req, httplib::Response& res, std::string body) const {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& [name, value] : req.headers) {
      if (HasControlCharacter(value)) {
        return Refuse(res, Problem(400, "bad-header", "Bad header",
                                   "header " + JsonEscape(name) + " holds a control character"));
      }
    }
    const std::string origin = req.get_header_value("Origin");
    if (Allowed(origin, options.allow_origins)) {
      res.set_header("Access-Control-Allow-Origin", origin);
      res.set_header("Vary", "Origin");
      if (req.method == "OPTIONS" && req.has_header("Access-Control-Request-Method")) {
        res.status = 204;
        res.set_header("Access-Control-Allow-Methods", "GET, POST, PUT, DELETE");
        res.set_header("Access-Control-Allow-Headers", "Content-Type, Authorization");
        res.set_header("Access-Control-Max-Age", "600");
        return;
      }
    }
    if (req.method != "GET" && req.method != "HEAD" && req.method != "OPTIONS" &&
        CrossSite(req, options.allow_origins)) {
      return Refuse(res,
                    Problem(403, "cross-origin", "Cross-origin request refused",
                            "a page on " + (origin.empty() ? std::string("another site") : origin) +
                                " may not send " + req.method +
                                " requests here; start the server with --allow-origin to permit "
                                "an origin"));
    }

    ApiRequest request{req.method, req.path, std::move(body), req.get_param_value("format")};
    for (const auto& [k, v] : req.params) request.query[k] = v;
    request.authorization = req.get_header_value("Authorization");
    request.content_type = req.get_header_value("Content-Type");
    request.accept = req.get_header_value("Accept");
    request.if_match = req.get_header_value("If-Match");
    request.if_none_match = req.get_header_value("If-None-Match");
    const auto watched = watcher.Add(req);
    request.cancel = &watched->cancel;
    ApiResponse out = api.Handle(request);
    const bool abandoned = watched->cancel;
    watcher.Remove(watched);
    res.status = out.status;
    if (!out.allow.empty()) res.set_header("Allow", out.allow);
    if (out.status == 401) res.set_header("WWW-Authenticate", "Bearer");
    for (const auto& [k, v] : out.headers) res.set_header(k, v);
    const std::size_t body_bytes = out.body.size();
    if (out.status != 204 && out.status != 304) {
      res.body = std::move(out.body);  // set_content would copy it
      res.set_header("Content-Type", out.content_type);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Unmatched paths share one label so a scan of random URLs cannot grow the metrics.
    const std::string route = out.route.empty() ? "unmatched" : out.route;
    // A request whose client hung up counts as 499 (nginx's "client closed request").
    metrics.Record(route, abandoned ? 499 : out.status, seconds);
    if (options.access_log) {
      // One write(2) a line: stderr's stdio lock made the workers queue.
      const std::string path = JsonEscape(req.path);
      std::string line(160 + req.method.size() + route.size() + path.size(), '\0');
      const int n = std::snprintf(line.data(), line.size(),
                                  "{\"method\":\"%s\",\"route\":\"%s\",\"path\":\"%s\","
                                  "\"status\":%d,\"ms\":%.3f,\"bytes\":%zu}\n",
                                  req.method.c_str(), route.c_str(), path.c_str(), out.status,
                                  1e3 * seconds, body_bytes);
      if (n > 0) {
        (void)!::write(STDERR_FILENO, line.data(),
                       std::min(static_cast<std::size_t>(n), line.size() - 1));
      }
    }
  }

  void Configure() {
    http.SetMaxWorkers(options.threads);
    http.set_keep_alive_max_count(100000);
    // A connection that sends nothing (or too slowly) for this long is closed.
    http.set_read_timeout(options.read_timeout_s, 0);
    http.set_keep_alive_timeout(options.read_timeout_s);
    http.set_payload_max_length(options.limits.max_body_bytes);
    http.set_socket_options([this](socket_t sock) {
      int yes = 1;
      ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
      // Accepted sockets inherit this: without it Nagle's algorithm holds the
      // body behind the headers until the client's delayed ACK (~40 ms).
      ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
      listen_fd = sock;
    });
    // Every path goes through Api, which owns 404 and 405. Bodies are read
    // through a ContentReader so httplib never applies its 8 KiB cap on
    // form-encoded bodies: whatever the content type, the body is JSON.
    auto with_body = [this](const httplib::Request& req, httplib::Response& res,
                            const httplib::ContentReader& reader) {
      // The reader fails once the body passes the payload limit (httplib then
      // closes the connection, as the rest of the body is still unread); the
      // limit is also checked here so it holds for chunked bodies.
      if (req.get_header_value("Content-Type").rfind("multipart/", 0) == 0) {
        // httplib would split the parts; a body is one JSON document.
        res.set_header("Connection", "close");
        return Refuse(res, Problem(415, "unsupported-media-type", "Unsupported media type",
                                   "a body is one JSON document, sent as any content type "
                                   "except multipart/*"));
      }
      const size_t limit = options.limits.max_body_bytes;
      std::string body;
      const uint64_t announced = req.get_header_value<uint64_t>("Content-Length");
      bool too_large = announced > limit;
      // One allocation of the announced size: growing by doubling would hold
      // up to twice the body per waiting request.
      if (!too_large) body.reserve(announced);
      const bool read = reader([&](const char* data, size_t n) {
        if (body.size() + n > limit) {
          too_large = true;
          return false;
        }
        body.append(data, n);
        return true;
      });
      if (too_large || !read) {
        const Problem p =
            too_large ? Problem(413, "payload-too-large", "Payload too large",
                                "the body exceeds the limit of " + std::to_string(limit) + " bytes")
                      : Problem(400, "incomplete-body", "Incomplete body",
                                "the request body could not be read");
        res.status = p.status();
        res.set_header("Connection", "close");
        res.set_content(p.Body(), "application/problem+json");
        return;
      }
      Answer(req, res, std::move(body));
    };
    auto without_body = [this](const httplib::Request& req, httplib::Response& res) {
      Answer(req, res, req.body);
    };
    // Answers are whole computed documents: Range is ignored (RFC 9110 lets a
    // server do so), or httplib would cut the JSON or answer 416. httplib
    // parses ranges into the request before routing; they are dropped here.
    http.set_pre_routing_handler([](const httplib::Request& req, httplib::Response&) {
      const_cast<httplib::Request&>(req).ranges.clear();
      return httplib::Server::HandlerResponse::Unhandled;
    });
    http.Get(".*", without_body);
    http.Delete(".*", without_body);
    http.Options(".*", without_body);
    http.Post(".*", with_body);
    http.Put(".*", with_body);
    http.Patch(".*", with_body);
    // Errors raised by httplib itself (413 over the body limit, 400 for a
    // malformed request line) get a problem+json body too.
    http.set_error_handler(
        httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
          if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
          const bool large = res.status == 413, range = res.status == 416;
          const Problem p(res.status,
                          large   ? "payload-too-large"
                          : range ? "bad-range"
                                  : "http-error",
                          large   ? "Payload too large"
                          : range ? "Bad Range header"
                                  : "HTTP error",
                          large   ? "the body exceeds the server's limit"
                          : range ? "the Range header is malformed; answers are computed "
                                    "documents, sent whole: send no Range header"
                                  : "the request could not be processed");
          res.set_content(p.Body(), "application/problem+json");
          return httplib::Server::HandlerResponse::Handled;
        }));
  }
};

HttpServer::HttpServer(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  impl_->Configure();
}

HttpServer::~HttpServer() = default;

int HttpServer::Bind() {
  const ServerOptions& o = impl_->options;
  if (!impl_->store) {
    std::fprintf(stderr, "cspace-server: %s\n", impl_->store_error.c_str());
    return -2;
  }
  if (o.demo_scene && !o.read_only && impl_->store->Count() == 0) {
    Scene demo;
    std::string error;
    if (!impl_->store->Create("demo: a room with furniture", 2, kDemoObstacles, &demo, &error)) {
      std::fprintf(stderr, "cspace-server: cannot store the demo scene: %s\n", error.c_str());
    }
  }
  const int port = o.port == 0 ? impl_->http.bind_to_any_port(o.host)
                               : (impl_->http.bind_to_port(o.host, o.port) ? o.port : -1);
  if (port < 0) {
    std::fprintf(stderr, "cspace-server: cannot bind %s:%d: %s\n", o.host.c_str(), o.port,
                 std::strerror(errno));
    return -1;
  }
  // httplib listens with a backlog of 5; a burst of connections from a load
  // generator would be refused. Linux lets listen() raise it on a bound socket.
  if (impl_->listen_fd >= 0) ::listen(impl_->listen_fd, SOMAXCONN);
  impl_->limiter.Start(port);
  return port;
}

bool HttpServer::Serve() {
  const bool ok = impl_->http.listen_after_bind();
  impl_->http.StopWorkers();  // the requests in flight are answered first
  return ok;
}

void HttpServer::Stop() { impl_->http.stop(); }

std::optional<std::string> ParseServerFlags(int argc, char** argv, int first, ServerOptions* o) {
  if (const char* t = std::getenv("CSPACE_TOKEN"); t != nullptr && *t != '\0') o->token = t;
  for (int i = first; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--no-access-log") {
      o->access_log = false;
      continue;
    }
    if (flag == "--no-demo-scene") {
      o->demo_scene = false;
      continue;
    }
    if (flag == "--read-only") {
      o->read_only = true;
      continue;
    }
    if (i + 1 >= argc) return "flag " + flag + " needs a value";
    const std::string value = argv[++i];
    try {
      if (flag == "--host") {
        o->host = value;
      } else if (flag == "--port") {
        o->port = std::stoi(value);
        if (o->port < 0 || o->port > 65535) return "--port must be in 0..65535";
      } else if (flag == "--store") {
        o->store = value;
      } else if (flag == "--data-dir") {
        o->data_dir = value;
      } else if (flag == "--threads") {
        o->threads = std::stoi(value);
        if (o->threads < 1 || o->threads > 4096) return "--threads must be in 1..4096";
      } else if (flag == "--compute-slots") {
        o->compute_slots = std::stoi(value);
        if (o->compute_slots < 0 || o->compute_slots > 1024)
          return "--compute-slots must be in 0..1024";
      } else if (flag == "--memory-mb") {
        const long long mb = std::stoll(value);
        if (mb < 16 || mb > (1 << 22)) return "--memory-mb must be in 16..4194304";
        o->memory_mb = static_cast<std::size_t>(mb);
      } else if (flag == "--compute-queue") {
        o->compute_queue = std::stoi(value);
        if (o->compute_queue < 0 || o->compute_queue > 65536)
          return "--compute-queue must be in 0..65536";
      } else if (flag == "--max-connections-per-client") {
        o->max_connections_per_client = std::stoi(value);
        if (o->max_connections_per_client < 0) return "--max-connections-per-client must be >= 0";
      } else if (flag == "--read-timeout-s") {
        o->read_timeout_s = std::stoi(value);
        if (o->read_timeout_s < 1 || o->read_timeout_s > 3600)
          return "--read-timeout-s must be in 1..3600";
      } else if (flag == "--max-body-mb") {
        const int mb = std::stoi(value);
        if (mb < 1 || mb > 4096) return "--max-body-mb must be in 1..4096";
        o->limits.max_body_bytes = static_cast<std::size_t>(mb) << 20;
      } else if (flag == "--max-vertices") {
        const long long n = std::stoll(value);
        if (n < 3) return "--max-vertices must be at least 3";
        o->limits.max_vertices_per_request = static_cast<std::size_t>(n);
        o->limits.max_vertices_per_polygon =
            std::min(o->limits.max_vertices_per_polygon, o->limits.max_vertices_per_request);
      } else if (flag == "--max-cells") {
        const long long n = std::stoll(value);
        if (n < 1) return "--max-cells must be positive";
        o->limits.max_grid_cells = static_cast<std::size_t>(n);
      } else if (flag == "--max-timeout-ms") {
        const double ms = std::stod(value);
        if (!(ms > 0)) return "--max-timeout-ms must be positive";
        o->limits.max_timeout_ms = ms;
        o->limits.default_timeout_ms = std::min(o->limits.default_timeout_ms, ms);
      } else if (flag == "--cache-mb") {
        const long long mb = std::stoll(value);
        if (mb < 0 || mb > (1 << 20)) return "--cache-mb must be in 0..1048576";
        o->cache_mb = static_cast<std::size_t>(mb);
      } else if (flag == "--allow-origin") {
        o->allow_origins.push_back(value);
      } else if (flag == "--token") {
        o->token = value;
      } else {
        return "unknown flag " + flag;
      }
    } catch (const std::exception&) {
      return "bad value for " + flag + ": " + value;
    }
  }
  return std::nullopt;
}

int RunServer(const ServerOptions& options) {
  std::error_code ec;
  if (options.store.empty()) std::filesystem::create_directories(options.data_dir, ec);
  if (ec) {
    std::fprintf(stderr, "cspace-server: cannot create data dir %s: %s\n", options.data_dir.c_str(),
                 ec.message().c_str());
    return 2;
  }
  // One descriptor per connection: lift the soft limit (often 1024) to the
  // hard one, so a thousand idle clients cannot exhaust it.
  rlimit files{};
  if (getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
    files.rlim_cur = std::min<rlim_t>(files.rlim_max, 1 << 16);
    setrlimit(RLIMIT_NOFILE, &files);
  }
  // Block the stop signals in every thread; one thread waits for them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);

  HttpServer server(options);
  const int port = server.Bind();
  if (port < 0) return port == -2 ? 2 : 1;  // 2: the data directory or store is unusable
  std::printf("cspace-server %s listening on http://%s:%d\n", Version(), options.host.c_str(),
              port);
  std::fflush(stdout);

  std::thread waiter([&server, stop_signals] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    server.Stop();
  });
  const bool ok = server.Serve();
  // Serve() can also end without a signal (socket error): wake the waiter.
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  return ok ? 0 : 1;
}

}  // namespace cspace::server
