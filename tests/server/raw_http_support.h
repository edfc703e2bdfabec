// A bare TCP client for the HTTP API's tests and benchmark: it sends exactly the bytes given
// (half-open requests, chunked bodies), which httplib::Client cannot be made to do.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace locomod::test {

/// What read_answer() got: status 0 when no complete answer arrived in time.
struct RawAnswer {
  int status = 0;
  std::string headers;
  std::string body;
};

/// One connection to 127.0.0.1:port, closed when it goes out of scope.
class RawConnection {
 public:
  /// Connects or throws; sends give up after `send_timeout`, so a server that stops reading
  /// cannot hang a test. `source` (another loopback address, "127.0.0.2") makes it another client.
  explicit RawConnection(int port, std::chrono::seconds send_timeout = std::chrono::seconds(10),
                         const std::string& source = "") {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) throw std::runtime_error("cannot create a socket");
    if (!source.empty()) {
      sockaddr_in from{};
      from.sin_family = AF_INET;
      inet_pton(AF_INET, source.c_str(), &from.sin_addr);
      if (bind(fd_, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0) {
        close(fd_);
        throw std::runtime_error("cannot connect from " + source);
      }
    }
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(port);
    timeval tv{static_cast<time_t>(send_timeout.count()), 0};
    setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      close(fd_);
      throw std::runtime_error("cannot connect to port " + std::to_string(port));
    }
  }
  ~RawConnection() { close(fd_); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  /// Sends all of `bytes`; false when the server closed or stopped reading.
  bool send(const std::string& bytes) {
    for (size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return false;
      done += size_t(n);
    }
    return true;
  }

  /// Whether the server has closed the connection (within `timeout`), reading and dropping
  /// whatever it sent before.
  bool closed_by_server(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      pollfd p{fd_, POLLIN, 0};
      if (left.count() <= 0 || poll(&p, 1, int(left.count())) <= 0) return false;
      char buf[65536];
      const ssize_t n = recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return true;
      buffer_.append(buf, size_t(n));
    }
  }

  /// Tells the server the request is complete (shutdown for writing), like a client that sends
  /// a body without a length and then waits for the answer.
  void finish_sending() { shutdown(fd_, SHUT_WR); }

  /// Reads one answer (status line, headers, a Content-Length body) within `timeout`.
  RawAnswer read_answer(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    RawAnswer a;
    size_t head_end = std::string::npos;
    while (true) {
      head_end = buffer_.find("\r\n\r\n");
      if (head_end != std::string::npos) {
        const size_t length = content_length(buffer_.substr(0, head_end));
        if (buffer_.size() >= head_end + 4 + length) {
          a.headers = buffer_.substr(0, head_end);
          a.body = buffer_.substr(head_end + 4, length);
          buffer_.erase(0, head_end + 4 + length);
          std::sscanf(a.headers.c_str(), "HTTP/1.%*d %d", &a.status);
          return a;
        }
      }
      if (!receive(end)) return a;
    }
  }

 private:
  static size_t content_length(const std::string& headers) {
    const size_t at = headers.find("Content-Length: ");
    return at == std::string::npos ? 0 : std::strtoul(headers.c_str() + at + 16, nullptr, 10);
  }
  bool receive(std::chrono::steady_clock::time_point end) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, int(left.count())) <= 0) return false;
    char buf[65536];
    const ssize_t n = recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) return false;
    buffer_.append(buf, size_t(n));
    return true;
  }
  int fd_ = -1;
  std::string buffer_;
};

/// A POST of `body` to `path` in chunks of `chunk` bytes (Transfer-Encoding: chunked).
inline std::string chunked_post(const std::string& path, const std::string& body, size_t chunk = 65536,
                                const std::string& content_type = "application/json") {
  std::string out = "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: " + content_type +
                    "\r\nTransfer-Encoding: chunked\r\n\r\n";
  char size[32];
  for (size_t at = 0; at < body.size(); at += chunk) {
    const size_t n = std::min(chunk, body.size() - at);
    std::snprintf(size, sizeof size, "%zx\r\n", n);
    out += size + body.substr(at, n) + "\r\n";
  }
  return out + "0\r\n\r\n";
}

/// The start of a request that never ends: what a hostile or stalled client leaves open.
inline const std::string kHalfOpenRequest = "POST /jobs HTTP/1.1\r\nHost: 127.0.0.1\r\n";

}  // namespace locomod::test
