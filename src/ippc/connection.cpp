#include "nidplan/ippc/connection.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

namespace nidplan::ippc {

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point deadlineAfter(double seconds) {
  if (!(seconds > 0.0))
    seconds = 0.0;
  // cap at a day: longer waits would overflow and are never meant
  seconds = std::min(seconds, 86400.0);
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Milliseconds left until `deadline` for poll(), at least 0, rounded up so a short wait still
// waits.
int millisecondsLeft(Clock::time_point deadline) {
  const auto left = std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
  if (left <= 0.0)
    return 0;
  return static_cast<int>(std::ceil(left));
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

// Waits for `events` on fd until the deadline; false on timeout. Retries on EINTR.
bool waitFor(int fd, short events, Clock::time_point deadline, const std::string& endpoint,
             const char* doing) {
  while (true) {
    // poll() with no time left still reports data that is there: a server that keeps sending
    // (a huge message) would never time out
    if (Clock::now() >= deadline)
      return false;
    pollfd p{};
    p.fd = fd;
    p.events = events;
    const int r = ::poll(&p, 1, millisecondsLeft(deadline));
    if (r > 0)
      return true;
    if (r == 0)
      return false;
    if (errno != EINTR)
      throw util::IoError(endpoint + ": " + doing + ": " + std::strerror(errno));
  }
}

}  // namespace

Connection Connection::open(const std::string& host, int port, double timeout_seconds) {
  const std::string endpoint = host + ":" + std::to_string(port);
  if (port <= 0 || port > 65535)
    throw util::IoError(endpoint + ": the port must be in 1..65535");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int gai = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (gai != 0)
    throw util::IoError(endpoint + ": cannot resolve the host: " + ::gai_strerror(gai));
  const auto deadline = deadlineAfter(timeout_seconds);
  std::string last_error = "no address";
  for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      last_error = std::strerror(errno);
      continue;
    }
    // non-blocking connect, so that the timeout applies to it too
    const int flags = ::fcntl(fd, F_GETFL, 0);
    ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      if (!waitFor(fd, POLLOUT, deadline, endpoint, "connect")) {
        ::close(fd);
        ::freeaddrinfo(found);
        throw util::IoError(endpoint + ": cannot connect: no answer within " +
                            seconds(timeout_seconds) + " s");
      }
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
      rc = err == 0 ? 0 : -1;
      errno = err;
    }
    if (rc != 0) {
      last_error = std::strerror(errno);
      ::close(fd);
      continue;
    }
    const int one = 1;
    // the protocol is small request/answer messages: do not let Nagle delay them
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    ::freeaddrinfo(found);
    return Connection(fd, endpoint);
  }
  ::freeaddrinfo(found);
  throw util::IoError(endpoint + ": cannot connect: " + last_error);
}

Connection::Connection(int fd, std::string endpoint)
    : fd_(fd), endpoint_(std::move(endpoint)), reader_(endpoint_) {}

Connection::Connection(Connection&& o) noexcept
    : fd_(o.fd_), endpoint_(std::move(o.endpoint_)), reader_(std::move(o.reader_)) {
  o.fd_ = -1;
}

Connection& Connection::operator=(Connection&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    endpoint_ = std::move(o.endpoint_);
    reader_ = std::move(o.reader_);
    o.fd_ = -1;
  }
  return *this;
}

Connection::~Connection() {
  close();
}

void Connection::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void Connection::send(const std::string& data, double timeout_seconds) {
  if (fd_ < 0)
    throw util::IoError(endpoint_ + ": the connection is closed");
  const auto deadline = deadlineAfter(timeout_seconds);
  std::size_t sent = 0;
  while (sent < data.size()) {
    if (!waitFor(fd_, POLLOUT, deadline, endpoint_, "send"))
      throw util::IoError(endpoint_ + ": cannot send: the server takes no data for " +
                          seconds(timeout_seconds) + " s");
    // MSG_NOSIGNAL: a closed peer is an error here, not a SIGPIPE that kills the program
    const ssize_t n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)
        continue;
      throw util::IoError(endpoint_ + ": cannot send: " + std::strerror(errno));
    }
    sent += static_cast<std::size_t>(n);
  }
}

xml::Element Connection::receive(double timeout_seconds) {
  if (fd_ < 0)
    throw util::IoError(endpoint_ + ": the connection is closed");
  const auto deadline = deadlineAfter(timeout_seconds);
  while (true) {
    if (std::optional<xml::Element> e = reader_.next())
      return std::move(*e);
    if (!waitFor(fd_, POLLIN, deadline, endpoint_, "receive"))
      throw util::IoError(endpoint_ + ": timed out: no message from the server within " +
                          seconds(timeout_seconds) + " s");
    char buf[8192];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)
        continue;
      throw util::IoError(endpoint_ + ": cannot receive: " + std::strerror(errno));
    }
    if (n == 0)
      throw util::IoError(endpoint_ + ": the server closed the connection" +
                          (reader_.hasPartial() ? " in the middle of a message" : ""));
    reader_.feed(buf, static_cast<std::size_t>(n));
  }
}

}  // namespace nidplan::ippc
