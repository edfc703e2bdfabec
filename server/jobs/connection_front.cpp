#include "server/jobs/connection_front.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <mutex>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "server/jobs/connection_stream.h"

namespace locomod {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// httplib refuses a longer request line or header line anyway (8 kB each).
constexpr size_t kMaxHead = 64 << 10;
// Like nginx's keepalive_requests: a connection is closed after this many, so that none is
// held forever by one client.
constexpr int kRequestsPerConnection = 1000;
// How often deadlines are checked: they are whole seconds, so this is precise enough.
constexpr milliseconds kSweep(100);
// After an answer that closes, the client's unread bytes are read and dropped this long before
// the socket is closed (a close with unread bytes sends a reset, which may destroy the answer).
constexpr milliseconds kLinger(1000);
constexpr int kRetryAfterSeconds = 2;
// File descriptors kept for the rest of the process (database, weight files, plugins, logs).
constexpr rlim_t kReservedFiles = 128;

struct Connection {
  int fd = -1;
  Peer peer;
  std::string buffer;           // read, not yet given to a request
  bool idle = true;             // no byte of its next request yet
  bool closing = false;         // answered, its unread input being dropped
  bool stream = false;          // its running request is an event stream
  bool close_after = false;     // set by the worker: the answer closed the connection
  int requests = 0;
  Clock::time_point since;      // waiting in its current state since
  Clock::time_point deadline;   // of the current state
};

/// Where the head (request line and headers) at the start of `b` ends, or npos.
size_t head_end(const std::string& b) {
  const size_t crlf = b.find("\n\r\n"), lf = b.find("\n\n");
  if (crlf == std::string::npos && lf == std::string::npos) return std::string::npos;
  return crlf != std::string::npos && (lf == std::string::npos || crlf < lf) ? crlf + 3 : lf + 2;
}

RequestHead parse_head(const std::string& b) {
  RequestHead h;
  const size_t line = b.find('\n');
  const size_t space = b.find(' ');
  if (space == std::string::npos || space > line) return h;
  h.method = b.substr(0, space);
  const size_t target_end = b.find_first_of(" ?\r\n", space + 1);
  h.path = b.substr(space + 1, target_end - space - 1);
  return h;
}

Peer describe(int fd, const sockaddr_storage& a) {
  Peer p;
  char text[INET6_ADDRSTRLEN] = "";
  const auto name = [&](const sockaddr_storage& s, std::string& ip, int& port) {
    if (s.ss_family == AF_INET) {
      const auto& v4 = reinterpret_cast<const sockaddr_in&>(s);
      inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
      port = ntohs(v4.sin_port);
    } else if (s.ss_family == AF_INET6) {
      const auto& v6 = reinterpret_cast<const sockaddr_in6&>(s);
      inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
      port = ntohs(v6.sin6_port);
    }
    ip = text;
  };
  name(a, p.ip, p.port);
  sockaddr_storage local{};
  socklen_t len = sizeof local;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&local), &len) == 0) name(local, p.local_ip, p.local_port);
  return p;
}

/// Raises the soft open-file limit to the hard one and returns it.
rlim_t raise_open_file_limit() {
  rlimit r{};
  if (getrlimit(RLIMIT_NOFILE, &r) != 0) return 1024;
  if (r.rlim_cur < r.rlim_max) {
    r.rlim_cur = r.rlim_max;
    setrlimit(RLIMIT_NOFILE, &r);
    getrlimit(RLIMIT_NOFILE, &r);
  }
  return r.rlim_cur;
}

std::string short_answer(int status, const char* reason, const std::string& message, bool retry) {
  const std::string body = nlohmann::json{{"error", message}}.dump() + "\n";
  return "HTTP/1.1 " + std::to_string(status) + " " + reason +
         "\r\nContent-Type: application/json\r\nConnection: close\r\n" +
         (retry ? "Retry-After: " + std::to_string(kRetryAfterSeconds) + "\r\n" : "") +
         "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

}  // namespace

class ConnectionFront::Loop {
 public:
  Loop(ConnectionLimits limits, Serve serve, IsStream is_stream)
      : limits_(limits), serve_(std::move(serve)), is_stream_(std::move(is_stream)) {
    epoll_ = epoll_create1(EPOLL_CLOEXEC);
    wake_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    spare_ = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (epoll_ < 0 || wake_ < 0) throw std::runtime_error("cannot create the connection front's event queue");
    add(wake_);
  }
  ~Loop() {
    for (int fd : {listen_, epoll_, wake_, spare_})
      if (fd >= 0) close(fd);
  }

  int bind(const std::string& host, int port);
  void run();
  void stop() {
    stopping_ = true;
    wake();
  }
  int listener() const { return listen_; }
  size_t max_open() const { return max_open_; }

 private:
  void add(int fd) {
    epoll_event e{};
    e.events = EPOLLIN;
    e.data.fd = fd;
    epoll_ctl(epoll_, EPOLL_CTL_ADD, fd, &e);
  }
  void wake() {
    const uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = write(wake_, &one, sizeof one);
  }
  void accept_all();
  void on_readable(int fd);
  void watch(std::unique_ptr<Connection> c);
  void dispatch(int fd);
  void work(std::unique_ptr<Connection> c, bool close_after);
  void take_back();
  void sweep();
  bool evict(const std::string& ip);
  void refuse(std::unique_ptr<Connection> c, int status, const char* reason, const std::string& message,
              bool retry = false);
  void linger(std::unique_ptr<Connection> c);
  void drop(std::unique_ptr<Connection> c);
  std::unique_ptr<Connection> take(int fd);

  const ConnectionLimits limits_;
  const Serve serve_;
  const IsStream is_stream_;
  int listen_ = -1, epoll_ = -1, wake_ = -1, spare_ = -1;
  size_t max_open_ = 0;
  std::atomic<bool> stopping_{false};

  // The front thread's own.
  std::unordered_map<int, std::unique_ptr<Connection>> waiting_;
  std::unordered_map<std::string, size_t> per_client_;
  size_t open_ = 0, streams_ = 0;
  std::unique_ptr<httplib::ThreadPool> workers_;

  // Handed back by the workers.
  std::mutex mutex_;
  std::vector<std::unique_ptr<Connection>> returned_;
};

int ConnectionFront::Loop::bind(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found)
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) + ": unknown address");
  for (addrinfo* a = found; a && listen_ < 0; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    // A backlog as long as the kernel allows: a burst of clients waits in it instead of having
    // its SYNs dropped and sent again a second later.
    if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 && listen(fd, SOMAXCONN) == 0) listen_ = fd;
    else close(fd);
  }
  freeaddrinfo(found);
  if (listen_ < 0) throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port));
  add(listen_);
  const rlim_t files = raise_open_file_limit();
  max_open_ = std::min<size_t>(limits_.max_connections, files > 2 * kReservedFiles ? files - kReservedFiles : files / 2);
  if (max_open_ < limits_.max_connections)
    spdlog::warn("serving at most {} connections, not {}: the open-file limit is {} (ulimit -n)", max_open_,
                 limits_.max_connections, files);
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  getsockname(listen_, reinterpret_cast<sockaddr*>(&bound), &len);
  return bound.ss_family == AF_INET6 ? ntohs(reinterpret_cast<sockaddr_in6&>(bound).sin6_port)
                                     : ntohs(reinterpret_cast<sockaddr_in&>(bound).sin_port);
}

void ConnectionFront::Loop::run() {
  if (stopping_ || listen_ < 0) return;
  // Streams take at most max_event_streams threads, so request_threads are always left for requests.
  workers_ = std::make_unique<httplib::ThreadPool>(limits_.request_threads + limits_.max_event_streams);
  epoll_event events[256];
  Clock::time_point last_sweep = Clock::now();
  while (!stopping_) {
    const int n = epoll_wait(epoll_, events, 256, int(kSweep.count()));
    for (int i = 0; i < n && !stopping_; ++i) {
      const int fd = events[i].data.fd;
      if (fd == listen_) accept_all();
      else if (fd == wake_) take_back();
      else on_readable(fd);
    }
    if (Clock::now() - last_sweep >= kSweep) {
      sweep();
      last_sweep = Clock::now();
    }
  }
  for (auto& [fd, c] : waiting_) close(fd);
  waiting_.clear();
  workers_->shutdown();  // running requests end; event streams see the server stopping
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& c : returned_) close(c->fd);
  returned_.clear();
}

void ConnectionFront::Loop::accept_all() {
  while (true) {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    const int fd = accept4(listen_, reinterpret_cast<sockaddr*>(&a), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      // Out of descriptors: accept with the spare one and close at once, rather than leave the
      // client queued and the listening socket ready for ever.
      if ((errno == EMFILE || errno == ENFILE) && spare_ >= 0) {
        close(spare_);
        const int shed = accept4(listen_, nullptr, nullptr, SOCK_CLOEXEC);
        if (shed >= 0) close(shed);
        spare_ = open("/dev/null", O_RDONLY | O_CLOEXEC);
        spdlog::warn("out of file descriptors: a connection was closed unanswered");
        continue;
      }
      return;
    }
    auto c = std::make_unique<Connection>();
    c->fd = fd;
    c->peer = describe(fd, a);
    c->since = Clock::now();
    c->deadline = c->since + limits_.header_timeout;
    ++open_;
    ++per_client_[c->peer.ip];
    if (open_ > max_open_ && !evict("")) {
      refuse(std::move(c), 503, "Service Unavailable", "the server is at its connection limit", true);
      continue;
    }
    if (per_client_[c->peer.ip] > limits_.max_connections_per_client && !evict(c->peer.ip)) {
      refuse(std::move(c), 503, "Service Unavailable", "too many connections from this address", true);
      continue;
    }
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    watch(std::move(c));
  }
}

void ConnectionFront::Loop::watch(std::unique_ptr<Connection> c) {
  const int fd = c->fd;
  const bool ready = !c->closing && head_end(c->buffer) != std::string::npos;
  add(fd);
  waiting_[fd] = std::move(c);
  if (ready) dispatch(fd);  // a pipelined request
}

std::unique_ptr<Connection> ConnectionFront::Loop::take(int fd) {
  const auto it = waiting_.find(fd);
  if (it == waiting_.end()) return nullptr;
  std::unique_ptr<Connection> c = std::move(it->second);
  waiting_.erase(it);
  epoll_ctl(epoll_, EPOLL_CTL_DEL, fd, nullptr);
  return c;
}

void ConnectionFront::Loop::on_readable(int fd) {
  const auto it = waiting_.find(fd);
  if (it == waiting_.end()) return;
  Connection& c = *it->second;
  char buf[16384];
  const ssize_t n = recv(fd, buf, sizeof buf, 0);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return;
  if (n <= 0) return drop(take(fd));  // the client is gone, or has ended its side mid-head
  if (c.closing) return;              // input after the answer: dropped
  c.buffer.append(buf, size_t(n));
  if (c.idle) {
    c.idle = false;
    if (c.requests > 0) c.deadline = Clock::now() + limits_.header_timeout;
  }
  if (head_end(c.buffer) != std::string::npos) return dispatch(fd);
  if (c.buffer.size() > kMaxHead)
    refuse(take(fd), 431, "Request Header Fields Too Large",
           "request line and headers longer than " + std::to_string(kMaxHead) + " bytes");
}

void ConnectionFront::Loop::dispatch(int fd) {
  std::unique_ptr<Connection> c = take(fd);
  c->stream = is_stream_(parse_head(c->buffer));
  if (c->stream && streams_ >= limits_.max_event_streams)
    return refuse(std::move(c), 503, "Service Unavailable",
                  std::to_string(streams_) + " event streams are open, the most this server serves", true);
  if (c->stream) ++streams_;
  // Under pressure no connection goes back to waiting for a next request.
  const bool close_after = open_ * 4 >= max_open_ * 3 || ++c->requests >= kRequestsPerConnection;
  Connection* running = c.release();
  workers_->enqueue([this, running, close_after] { work(std::unique_ptr<Connection>(running), close_after); });
}

void ConnectionFront::Loop::work(std::unique_ptr<Connection> c, bool close_after) {
  {
    ConnectionStream stream(c->fd, c->peer, std::move(c->buffer), limits_.read_timeout, limits_.write_timeout,
                            Clock::now() + limits_.body_timeout);
    bool closed = false;
    bool kept = false;
    try {
      kept = serve_(stream, close_after, closed);
    } catch (const std::exception& e) {
      spdlog::error("a request failed outside its handler: {}", e.what());
    }
    c->close_after = !kept || closed || close_after || stream.answer_closes();
    c->buffer = stream.leftover();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    returned_.push_back(std::move(c));
  }
  wake();
}

void ConnectionFront::Loop::take_back() {
  uint64_t count = 0;
  [[maybe_unused]] const ssize_t n = read(wake_, &count, sizeof count);
  std::vector<std::unique_ptr<Connection>> back;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    back.swap(returned_);
  }
  const Clock::time_point now = Clock::now();
  for (auto& c : back) {
    if (c->stream) --streams_;
    c->stream = false;
    if (c->close_after) {
      linger(std::move(c));
      continue;
    }
    c->idle = c->buffer.empty();
    c->since = now;
    c->deadline = now + (c->idle ? limits_.keep_alive_timeout : limits_.header_timeout);
    watch(std::move(c));
  }
}

void ConnectionFront::Loop::sweep() {
  const Clock::time_point now = Clock::now();
  std::vector<int> late;
  for (const auto& [fd, c] : waiting_)
    if (c->deadline <= now) late.push_back(fd);
  for (int fd : late) {
    std::unique_ptr<Connection> c = take(fd);
    if (c->closing || c->idle) drop(std::move(c));  // as nginx: an idle connection just closes
    else
      refuse(std::move(c), 408, "Request Timeout",
             "request head not complete within " + std::to_string(limits_.header_timeout.count()) + " ms");
  }
}

bool ConnectionFront::Loop::evict(const std::string& ip) {
  // Closing first, then idle, then waiting for its head; the longest-waiting of them.
  const auto rank = [](const Connection& c) { return c.closing ? 0 : c.idle ? 1 : 2; };
  const Connection* victim = nullptr;
  for (const auto& [fd, c] : waiting_) {
    if (!ip.empty() && c->peer.ip != ip) continue;
    if (!victim || rank(*c) < rank(*victim) || (rank(*c) == rank(*victim) && c->since < victim->since))
      victim = c.get();
  }
  if (!victim) return false;
  drop(take(victim->fd));
  return true;
}

void ConnectionFront::Loop::refuse(std::unique_ptr<Connection> c, int status, const char* reason,
                                   const std::string& message, bool retry) {
  const std::string answer = short_answer(status, reason, message, retry);
  [[maybe_unused]] const ssize_t n = send(c->fd, answer.data(), answer.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  linger(std::move(c));
}

void ConnectionFront::Loop::linger(std::unique_ptr<Connection> c) {
  shutdown(c->fd, SHUT_WR);
  c->closing = true;
  c->buffer.clear();
  c->since = Clock::now();
  c->deadline = c->since + kLinger;
  watch(std::move(c));
}

void ConnectionFront::Loop::drop(std::unique_ptr<Connection> c) {
  close(c->fd);
  --open_;
  const auto it = per_client_.find(c->peer.ip);
  if (it != per_client_.end() && --it->second == 0) per_client_.erase(it);
}

ConnectionFront::ConnectionFront(ConnectionLimits limits, Serve serve, IsStream is_stream)
    : loop_(std::make_unique<Loop>(limits, std::move(serve), std::move(is_stream))) {}
ConnectionFront::~ConnectionFront() = default;
int ConnectionFront::bind(const std::string& host, int port) { return loop_->bind(host, port); }
int ConnectionFront::listener() const { return loop_->listener(); }
void ConnectionFront::run() { loop_->run(); }
void ConnectionFront::stop() { loop_->stop(); }
size_t ConnectionFront::max_connections() const { return loop_->max_open(); }

}  // namespace locomod
