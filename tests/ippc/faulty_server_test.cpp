// Fault test: `nidplan ippc-client` against servers that misbehave (on 127.0.0.1, scripted in
// the test): one that stalls, one that drips a byte at a time, one that closes mid-message,
// one that sends malformed, binary or huge XML. Each time the client says what happened and
// exits with code 2; it never hangs or crashes. The server waits far longer than the client's
// --io-timeout, so a "timed out" message is the client's own timer.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include "support/run_nidplan.h"

namespace {

const std::string kProblem =
    std::string(NIDPLAN_TEST_DATA) + "/ppddl/small_triangle_tireworld.pddl";
constexpr int kServerPatienceMs = 30000;  // far beyond the client's --io-timeout

// Accepts one client and runs `script` on its socket, then waits for the client to close.
class ScriptedServer {
 public:
  using Script = std::function<void(int fd)>;
  explicit ScriptedServer(Script script) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr;
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) ||
        ::listen(listen_fd_, 1) ||
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len))
      throw std::runtime_error("scripted server: cannot listen on 127.0.0.1");
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this, script] {
      pollfd p{listen_fd_, POLLIN, 0};
      if (::poll(&p, 1, kServerPatienceMs) <= 0)
        return;
      const int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd < 0)
        return;
      script(fd);
      waitForClose(fd);
      ::close(fd);
    });
  }
  ~ScriptedServer() {
    thread_.join();
    ::close(listen_fd_);
  }
  ScriptedServer(const ScriptedServer&) = delete;
  ScriptedServer& operator=(const ScriptedServer&) = delete;

  int port() const { return port_; }

  /// Sends all of `text`; false once the client has gone.
  static bool send(int fd, const std::string& text) {
    std::size_t sent = 0;
    while (sent < text.size()) {
      const ssize_t n = ::send(fd, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
      if (n <= 0)
        return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }

  /// Reads (and drops) what the client sends until it closes, at most kServerPatienceMs.
  static void waitForClose(int fd) {
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(kServerPatienceMs);
    char buf[4096];
    while (std::chrono::steady_clock::now() < until) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 100) > 0 && ::recv(fd, buf, sizeof buf, 0) <= 0)
        return;
    }
  }

 private:
  int listen_fd_ = -1, port_ = 0;
  std::thread thread_;
};

const std::string kInit =
    "<session-init><sessionID>1</sessionID><setting><rounds>1</rounds>"
    "<allowed-time>900000</allowed-time><allowed-turns>10</allowed-turns>"
    "</setting></session-init>\n";

// The client's run against `script`: exit code 2 and `message` on stderr.
void expectClientError(const ScriptedServer::Script& script, const std::string& message) {
  ScriptedServer server(script);
  const auto r = nidplan::testing::runNidplan("ippc-client " + kProblem + " --port " +
                                              std::to_string(server.port()) +
                                              " --planner random --io-timeout 0.5");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

}  // namespace

TEST(FaultyServer, AServerThatNeverAnswersTimesOut) {
  expectClientError([](int) {}, ": timed out: no message from the server within 0.5 s");
}

TEST(FaultyServer, AServerThatStallsAfterTheSessionInitTimesOut) {
  expectClientError([](int fd) { ScriptedServer::send(fd, kInit); },
                    ": timed out: no message from the server within 0.5 s");
}

// A byte every 50 ms never completes a message within the timeout, however busy the line is.
TEST(FaultyServer, AServerThatDripsBytesTimesOut) {
  expectClientError(
      [](int fd) {
        for (char c : kInit + kInit) {
          if (!ScriptedServer::send(fd, std::string(1, c)))
            return;
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
      },
      ": timed out: no message from the server within 0.5 s");
}

TEST(FaultyServer, AServerThatClosesMidMessageIsReported) {
  ScriptedServer server([](int fd) {
    ScriptedServer::send(fd, kInit.substr(0, 40));
    ::shutdown(fd, SHUT_RDWR);
  });
  const auto r = nidplan::testing::runNidplan("ippc-client " + kProblem + " --port " +
                                              std::to_string(server.port()) + " --io-timeout 0.5");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("the server closed the connection in the middle of a message"),
            std::string::npos)
      << r.err;
}

TEST(FaultyServer, MalformedXmlNamesItsLineAndColumn) {
  expectClientError(
      [](int fd) { ScriptedServer::send(fd, "<session-init>\n<sessionID>1</session>"); },
      ":2:13: malformed XML: expected </sessionID>");
}

TEST(FaultyServer, BinaryGarbageIsRefused) {
  expectClientError(
      [](int fd) { ScriptedServer::send(fd, std::string("\x00\xff\x01<\x80\x00", 6) + "\n"); },
      "malformed XML");
}

TEST(FaultyServer, NestingBeyondTheBoundIsRefused) {
  std::string deep;
  for (int i = 0; i < 100000; ++i)
    deep += "<a>";
  expectClientError([&deep](int fd) { ScriptedServer::send(fd, deep); },
                    "nested more than 64 deep");
}

// 17 MiB in one element: the client refuses it at its 16 MiB bound, or, if reading that much
// takes it longer, at its --io-timeout (a server that keeps sending does not keep it past it);
// either way it says so and exits 2.
TEST(FaultyServer, AHugeMessageIsRefused) {
  ScriptedServer server([](int fd) {
    if (!ScriptedServer::send(fd, "<session-init><sessionID>"))
      return;
    const std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 17; ++i)
      if (!ScriptedServer::send(fd, chunk))
        return;
  });
  const auto r = nidplan::testing::runNidplan("ippc-client " + kProblem + " --port " +
                                              std::to_string(server.port()) + " --io-timeout 0.5");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(r.err.find("a message longer than 16777216 bytes") != std::string::npos ||
              r.err.find("timed out: no message from the server within 0.5 s") != std::string::npos)
      << r.err;
}
