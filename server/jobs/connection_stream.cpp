#include "server/jobs/connection_stream.h"

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace locomod {

namespace {

// An answer's head is a status line and a few headers; past this it is not looked at.
constexpr size_t kMaxHead = 16 << 10;

}  // namespace

ConnectionStream::ConnectionStream(int fd, const Peer& peer, std::string buffered,
                                   std::chrono::milliseconds read_timeout, std::chrono::milliseconds write_timeout,
                                   Clock::time_point deadline)
    : fd_(fd),
      peer_(peer),
      buffer_(std::move(buffered)),
      read_timeout_(read_timeout),
      write_timeout_(write_timeout),
      deadline_(deadline) {}

bool ConnectionStream::wait(short events, std::chrono::milliseconds timeout) const {
  pollfd p{fd_, short(events | POLLRDHUP), 0};
  const int ready = poll(&p, 1, int(std::max<std::chrono::milliseconds::rep>(timeout.count(), 0)));
  if (ready <= 0) return false;
  if (p.revents & (POLLERR | POLLNVAL)) return false;
  // A hang-up still lets the bytes already sent be read; nothing written reaches anyone.
  if ((events & POLLOUT) && (p.revents & (POLLHUP | POLLRDHUP))) return false;
  return (p.revents & (events | POLLHUP | POLLRDHUP)) != 0;
}

bool ConnectionStream::is_readable() const {
  if (taken_ < buffer_.size()) return true;
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now());
  return wait(POLLIN, std::min(read_timeout_, left));
}

bool ConnectionStream::is_writable() const { return wait(POLLOUT, write_timeout_); }

ssize_t ConnectionStream::read(char* ptr, size_t size) {
  if (taken_ < buffer_.size()) {
    const size_t n = std::min(size, buffer_.size() - taken_);
    std::memcpy(ptr, buffer_.data() + taken_, n);
    taken_ += n;
    return ssize_t(n);
  }
  while (is_readable()) {
    const ssize_t n = recv(fd_, ptr, size, 0);
    if (n >= 0 || (errno != EAGAIN && errno != EINTR)) return n;
  }
  return -1;
}

ssize_t ConnectionStream::write(const char* ptr, size_t size) {
  while (is_writable()) {
    const ssize_t n = send(fd_, ptr, size, MSG_NOSIGNAL);
    if (n >= 0) {
      note_head(ptr, size_t(n));
      return n;
    }
    if (errno != EAGAIN && errno != EINTR) return -1;
  }
  return -1;
}

void ConnectionStream::note_head(const char* ptr, size_t size) {
  if (head_done_) return;
  head_.append(ptr, std::min(size, kMaxHead - std::min(kMaxHead, head_.size())));
  const size_t end = head_.find("\r\n\r\n");
  if (end == std::string::npos && head_.size() < kMaxHead) return;
  head_done_ = true;
  std::string lower = head_.substr(0, end);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  closes_ = lower.find("\r\nconnection: close") != std::string::npos;
  head_.clear();
}

void ConnectionStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  ip = peer_.ip;
  port = peer_.port;
}

void ConnectionStream::get_local_ip_and_port(std::string& ip, int& port) const {
  ip = peer_.local_ip;
  port = peer_.local_port;
}

}  // namespace locomod
