#pragma once
// A TCP client connection (POSIX sockets) that exchanges XML elements. Every wait has a
// timeout (poll), so a server that stops answering gives an error, never a hang. Errors are
// util::IoError naming HOST:PORT and the system's reason; malformed XML from the server is
// util::InputError.

#include <string>

#include "nidplan/ippc/xml.h"

namespace nidplan::ippc {

class Connection {
 public:
  /// Connects to `host` (a name or a numeric address) at `port`, giving up after
  /// `timeout_seconds`.
  static Connection open(const std::string& host, int port, double timeout_seconds);

  Connection(Connection&& o) noexcept;
  Connection& operator=(Connection&& o) noexcept;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  ~Connection();

  /// "HOST:PORT", for messages.
  const std::string& endpoint() const { return endpoint_; }
  bool isOpen() const { return fd_ >= 0; }

  /// Sends all of `data`, waiting at most `timeout_seconds` in all.
  void send(const std::string& data, double timeout_seconds);
  void send(const xml::Element& e, double timeout_seconds) { send(xml::write(e), timeout_seconds); }
  /// The next element from the server, waiting at most `timeout_seconds` in all. IoError when
  /// the time runs out or the server closes the connection.
  xml::Element receive(double timeout_seconds);
  void close();

 private:
  Connection(int fd, std::string endpoint);

  int fd_ = -1;
  std::string endpoint_;
  xml::StreamReader reader_;
};

}  // namespace nidplan::ippc
