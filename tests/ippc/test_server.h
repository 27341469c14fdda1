#pragma once
// A small IPPC server for the tests, following mdpsim's protocol (the IPPC's server, as
// docs/planners.md describes the client's side): it simulates the converted problem with the rule
// simulator, sends states without static facts, enforces the turn limit, answers disabled and
// unknown actions with the error that ends the round, and ends rounds and the session with
// its own counts. It listens on 127.0.0.1 only, on an ephemeral port, and every wait is
// bounded, so a test never hangs.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "nidplan/ippc/xml.h"
#include "nidplan/planning/simulator.h"
#include "nidplan/planning/task.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/util/random.h"

namespace nidplan::ippc_test {

struct ServerConfig {
  std::string problem = "p01";
  int rounds = 3;
  int turns = 20;
  long long allowed_time_ms = 900000;  // not counted down: the tests take no real time
  std::uint64_t seed = 7;
  /// After <session-init>, answer nothing more (a server that hangs).
  bool silent_after_init = false;
  /// Write each state in two pieces, and the last <end-round> and <end-session> in one piece,
  /// as TCP may deliver them.
  bool split_writes = true;
  /// Close the connection in the middle of the first state.
  bool close_mid_state = false;
  /// An action the server does not know (as if its grounding had none such), answered with
  /// the bad-action error.
  std::string unknown_action;
  /// When set: the server's whole answer to the first <round-request>, verbatim (a broken
  /// server); then it waits for the client to close.
  std::string raw_round;
};

struct ServerRound {
  bool goal = false;
  int turns_used = 0;
  double metric = 0.0;
  std::string error;  // the error sent, if any
};

struct ServerLog {
  std::string client_name, problem;
  std::vector<ServerRound> rounds;
  int successes = 0;
  double metric_total = 0.0;
  std::string metric_average, turn_average;  // as sent (printed like mdpsim: 6 digits)
  std::string received;                      // every byte the client sent
  bool client_closed = false;
  std::string failure;  // what went wrong on the server's side, empty if nothing
};

class TestServer {
 public:
  TestServer(const relational::io::ConvertedProblem& problem, ServerConfig config)
      : problem_(problem), config_(std::move(config)), task_(problem.domain) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = 0;  // ephemeral
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) ||
        ::listen(listen_fd_, 1))
      throw std::runtime_error("test server: cannot listen on 127.0.0.1");
    socklen_t len = sizeof addr;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this]() { serve(); });
  }
  ~TestServer() {
    join();
    if (listen_fd_ >= 0)
      ::close(listen_fd_);
  }
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  int port() const { return port_; }
  /// Waits for the session to end (at most a few seconds) and returns what the server saw.
  const ServerLog& join() {
    if (thread_.joinable())
      thread_.join();
    return log_;
  }

 private:
  static constexpr int kWaitMs = 5000;  // no test step takes this long

  static std::string lower(std::string s) {
    for (char& c : s)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }
  static std::string number(double v) {
    std::ostringstream os;
    os << v;  // as mdpsim prints doubles
    return os.str();
  }

  void write(const std::string& s) {
    std::size_t sent = 0;
    while (sent < s.size()) {
      const ssize_t n = ::send(fd_, s.data() + sent, s.size() - sent, MSG_NOSIGNAL);
      if (n <= 0)
        return;
      sent += static_cast<std::size_t>(n);
    }
  }
  void writeSplit(const std::string& s) {
    if (!config_.split_writes || s.size() < 2) {
      write(s);
      return;
    }
    write(s.substr(0, s.size() / 2));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    write(s.substr(s.size() / 2));
  }

  // The next client message, or nullopt when the client closed or kWaitMs passed.
  std::optional<ippc::xml::Element> read() {
    while (true) {
      try {
        if (auto e = reader_.next())
          return e;
      } catch (const std::exception& err) {
        log_.failure = std::string("malformed client message: ") + err.what();
        return std::nullopt;
      }
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, kWaitMs) <= 0)
        return std::nullopt;
      char buf[4096];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) {
        log_.client_closed = true;
        return std::nullopt;
      }
      log_.received.append(buf, static_cast<std::size_t>(n));
      reader_.feed(buf, static_cast<std::size_t>(n));
    }
  }
  // Reads until the client closes (the server never closes first), at most kWaitMs.
  void awaitClose() {
    while (read()) {
    }
  }
  bool expect(const std::optional<ippc::xml::Element>& e, const char* name) {
    if (e && e->name == name)
      return true;
    if (log_.failure.empty())
      log_.failure = std::string("expected <") + name + ">, got " +
                     (e ? "<" + e->name + ">" : std::string("nothing"));
    return false;
  }

  std::string stateXml(const relational::State& s, double reward) const {
    std::string x = "<state>";
    if (task_.isGoal(s))
      x += "<is-goal/>";
    const auto& symbols = problem_.domain.symbols;
    for (relational::GroundAtom a : s.facts()) {
      const auto sym = relational::atomSymbol(a);
      x += "<atom><predicate>" + problem_.symbol_names[sym] + "</predicate>";
      for (int k = 0; k < symbols[sym].arity; ++k)
        x += "<term>" + problem_.object_names[relational::atomArg(a, k)] + "</term>";
      x += "</atom>";
    }
    x += "<fluent><function>reward</function><value>" + number(reward) + "</value></fluent>";
    return x + "</state>";
  }

  // The action an <act> names, looked up by PPDDL names; nullopt if unknown.
  std::optional<relational::GroundAction> action(const ippc::xml::Element& act,
                                                 std::string& text) const {
    const ippc::xml::Element* a = act.child("action");
    if (a == nullptr || !a->has("name"))
      return std::nullopt;
    std::vector<std::string> params = {a->childText("name")};
    for (const auto& t : a->children)
      if (t.name == "term")
        params.push_back(t.text);
    text = "(" + params[0];
    for (std::size_t i = 1; i < params.size(); ++i)
      text += " " + params[i];
    text += ")";
    relational::GroundAction g;
    bool found = false;
    for (std::size_t i = 0; i < problem_.symbol_names.size(); ++i) {
      const auto id = static_cast<relational::SymbolId>(i);
      if (problem_.domain.symbols[id].isAction() &&
          lower(problem_.symbol_names[i]) == lower(params[0])) {
        g.symbol = id;
        found = true;
      }
    }
    if (!found || static_cast<int>(params.size()) - 1 != problem_.domain.symbols[g.symbol].arity)
      return std::nullopt;
    for (std::size_t k = 1; k < params.size(); ++k) {
      bool known = false;
      for (std::size_t o = 0; o < problem_.object_names.size(); ++o)
        if (lower(problem_.object_names[o]) == lower(params[k])) {
          g.args[k - 1] = static_cast<relational::ObjectIndex>(o);
          known = true;
        }
      if (!known)
        return std::nullopt;
    }
    g.arity = static_cast<std::uint8_t>(params.size() - 1);
    return g;
  }

  void serve() {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, kWaitMs) <= 0) {
      log_.failure = "no client connected";
      return;
    }
    fd_ = ::accept(listen_fd_, nullptr, nullptr);
    if (fd_ < 0) {
      log_.failure = "accept failed";
      return;
    }
    session();
    ::close(fd_);
    fd_ = -1;
  }

  void session() {
    const auto request = read();
    if (!expect(request, "session-request"))
      return;
    log_.client_name = request->childText("name");
    log_.problem = request->childText("problem");
    if (log_.problem != config_.problem) {
      write("<error>bad problem \"" + log_.problem + "\"</error>\n");
      awaitClose();
      return;
    }
    write("<session-init><sessionID>1</sessionID><setting><rounds>" +
          std::to_string(config_.rounds) + "</rounds><allowed-time>" +
          std::to_string(config_.allowed_time_ms) + "</allowed-time><allowed-turns>" +
          std::to_string(config_.turns) + "</allowed-turns></setting></session-init>\n");
    if (config_.silent_after_init) {
      awaitClose();
      return;
    }
    const planning::RuleSimulator sim(task_);
    long long total_turns = 0;
    for (int round = 1; round <= config_.rounds; ++round) {
      if (!expect(read(), "round-request"))
        return;
      if (!config_.raw_round.empty()) {
        write(config_.raw_round);
        awaitClose();
        return;
      }
      write("<round-init><sessionID>1</sessionID><round>" + std::to_string(round) +
            "</round><time-left>" + std::to_string(config_.allowed_time_ms) +
            "</time-left><rounds-left>" + std::to_string(config_.rounds - round) +
            "</rounds-left></round-init>\n");
      util::Rng world(util::Rng::derive(config_.seed, static_cast<std::uint64_t>(round)));
      relational::State s = problem_.domain.state;
      double reward = 0.0;
      ServerRound r;
      int turn = 1;
      bool running = config_.allowed_time_ms > 0;  // mdpsim: no turn without time left
      while (running && turn <= config_.turns && !task_.isGoal(s)) {
        const std::string state = stateXml(s, reward) + "\n";
        if (config_.close_mid_state) {
          write(state.substr(0, state.size() / 2));
          return;
        }
        writeSplit(state);
        const auto m = read();
        if (!m) {
          if (log_.failure.empty())
            log_.failure = "no action from the client";
          return;
        }
        if (m->name == "done") {
          running = false;
        } else if (m->name == "act") {
          std::string text;
          const auto a = action(*m, text);
          const bool unknown =
              !config_.unknown_action.empty() && text.rfind("(" + config_.unknown_action, 0) == 0;
          if (!a || unknown) {
            r.error = "bad action \"" + text + "\"";
          } else if (task_.coverage().cover(s, *a).by_default) {
            r.error = "disabled action \"" + text + "\"";
          } else {
            const planning::Transition t = sim.sample(s, *a, world);
            reward += t.reward;
            s = t.next;
            if (task_.isGoal(s))
              reward += problem_.domain.goal.reward;
            ++turn;
          }
          if (!r.error.empty()) {
            write("<error>" + r.error + "</error>\n");
            running = false;
          }
        } else {
          log_.failure = "unexpected <" + m->name + "> from the client";
          return;
        }
      }
      r.goal = task_.isGoal(s);
      r.turns_used = turn - 1;
      r.metric = reward;
      log_.metric_total += reward;
      if (r.goal) {
        ++log_.successes;
        total_turns += r.turns_used;
      }
      log_.rounds.push_back(r);
      std::string end = "<end-round><sessionID>1</sessionID><round>" + std::to_string(round) +
                        "</round>" + stateXml(s, reward) + (r.goal ? "<goal-reached/>" : "") +
                        "<time-spent>3</time-spent><turns-used>" + std::to_string(r.turns_used) +
                        "</turns-used></end-round>\n";
      if (round < config_.rounds || !config_.split_writes)
        write(end);
      else
        pending_ = end;  // sent together with <end-session>
    }
    std::string summary =
        "<end-session><sessionID>1</sessionID><rounds>" + std::to_string(config_.rounds) +
        "</rounds><goals><failed>" + std::to_string(config_.rounds - log_.successes) +
        "</failed><reached><successes>" + std::to_string(log_.successes) + "</successes>";
    if (log_.successes > 0) {
      log_.turn_average = number(static_cast<double>(total_turns) / log_.successes);
      summary +=
          "<time-average>3</time-average><turn-average>" + log_.turn_average + "</turn-average>";
    }
    summary += "</reached></goals>";
    if (config_.rounds > 0) {
      log_.metric_average = number(log_.metric_total / config_.rounds);
      summary += "<metric-average>" + log_.metric_average + "</metric-average>";
    }
    summary += "</end-session>\n";
    write(pending_ + summary);
    awaitClose();
  }

  const relational::io::ConvertedProblem& problem_;
  ServerConfig config_;
  planning::PlanningTask task_;
  int listen_fd_ = -1;
  int fd_ = -1;
  int port_ = 0;
  ippc::xml::StreamReader reader_{"client"};
  std::string pending_;
  ServerLog log_;
  std::thread thread_;
};

}  // namespace nidplan::ippc_test
