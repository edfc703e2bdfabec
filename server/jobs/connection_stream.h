// One HTTP request's view of a connection held by the connection front (connection_front.h):
// the bytes the front already read (the request head), then the socket, every wait bounded.
#pragma once

#include <chrono>
#include <string>

#include <httplib.h>

namespace locomod {

/// Where a connection comes from and goes to, as httplib reports it to a route.
struct Peer {
  std::string ip;
  int port = 0;
  std::string local_ip;
  int local_port = 0;
};

/// An httplib::Stream over a non-blocking socket that starts with `buffered` bytes. A read waits
/// at most `read_timeout` for each byte and never past `deadline`; a write at most
/// `write_timeout`. It notes whether the answer it carried said "Connection: close" (httplib
/// writes the header but keeps reading), and what of the buffer httplib left (a pipelined request).
class ConnectionStream : public httplib::Stream {
 public:
  using Clock = std::chrono::steady_clock;
  ConnectionStream(int fd, const Peer& peer, std::string buffered, std::chrono::milliseconds read_timeout,
                   std::chrono::milliseconds write_timeout, Clock::time_point deadline);

  bool is_readable() const override;
  /// False also once the client has hung up, so that an event stream ends at its next check.
  bool is_writable() const override;
  ssize_t read(char* ptr, size_t size) override;
  ssize_t write(const char* ptr, size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  socket_t socket() const override { return fd_; }

  /// Whether the answer's head said "Connection: close".
  bool answer_closes() const { return closes_; }
  /// The buffered bytes httplib has not read.
  std::string leftover() const { return buffer_.substr(taken_); }

 private:
  bool wait(short events, std::chrono::milliseconds timeout) const;
  void note_head(const char* ptr, size_t size);
  int fd_;
  const Peer& peer_;
  std::string buffer_;
  size_t taken_ = 0;
  std::chrono::milliseconds read_timeout_, write_timeout_;
  Clock::time_point deadline_;
  std::string head_;  // the start of the answer, up to its blank line
  bool head_done_ = false;
  bool closes_ = false;
};

}  // namespace locomod
