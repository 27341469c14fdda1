#include "tuning_checkpoint.h"

#include <optional>
#include <stdexcept>

#include "checkpoint_consistency.h"
#include "nidplan/tuning/elitist_cma_es.h"
#include "nidplan/tuning/monte_carlo_search.h"
#include "nidplan/util/json_integer.h"
#include "nidplan/util/key_difference.h"

namespace nidplan::tuning::detail {

namespace {

using nlohmann::json;
using Phase = RestartState::Phase;

json toJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
Eigen::VectorXd vectorFrom(const json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
json toJson(const Measures& m) {
  return {m.d, m.c, m.m, m.l, m.i, m.g, m.s};
}
// The readers use at(): on a const json, operator[] with a missing key or index only asserts.
Measures measuresFrom(const json& j) {
  if (!j.is_array() || j.size() != 7)
    throw std::runtime_error("measures: expected 7 numbers");
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(),
          j.at(3).get<double>(), j.at(4).get<double>(), j.at(5).get<double>(),
          j.at(6).get<double>()};
}
json toJson(const Pool& p) {
  return {{"sum", toJson(p.sum)},
          {"runs", p.runs},
          {"gamma_sum", p.gamma_sum},
          {"gamma_squares", p.gamma_squares},
          {"measurements", p.measurements}};
}
Pool poolFrom(const json& j) {
  Pool p{measuresFrom(j.at("sum")), util::jsonInteger<std::size_t>(j.at("runs")),
         j.at("gamma_sum").get<double>(), j.at("gamma_squares").get<double>(),
         util::jsonInteger<std::size_t>(j.at("measurements"))};
  if (p.runs == 0 || p.measurements == 0)
    throw std::runtime_error("an incumbent without measurements");
  return p;
}
json toJson(const BestCandidate& b) {
  return {{"y", toJson(b.y)}, {"gamma", b.gamma}, {"measures", toJson(b.measures)}};
}
BestCandidate bestFrom(const json& j, Eigen::Index dimension) {
  BestCandidate b{vectorFrom(j.at("y")), j.at("gamma").get<double>(),
                  measuresFrom(j.at("measures"))};
  if (b.y.size() != dimension)
    throw std::runtime_error("a candidate of the wrong dimension");
  return b;
}
json toJson(const std::vector<LogRow>& rows) {
  json log = json::array();
  for (const LogRow& r : rows)
    log.push_back({r.restart, r.evaluation, r.best_gamma, r.best_success});
  return log;
}
std::vector<LogRow> logFrom(const json& j) {
  std::vector<LogRow> rows;
  for (const auto& row : j) {
    if (!row.is_array() || row.size() != 4)
      throw std::runtime_error("a log row is not [restart, evaluation, gamma, s]");
    rows.push_back({util::jsonInteger<std::size_t>(row.at(0)),
                    util::jsonInteger<std::size_t>(row.at(1)), row.at(2).get<double>(),
                    row.at(3).get<double>()});
  }
  return rows;
}

// ": lambda 40 in the checkpoint, 20 now", or what tells the trials' keys apart; "" if the
// checkpoint's settings are not an object.
std::string settingsDifference(const json& was, const json& now) {
  if (!was.is_object())
    return "";
  auto text = [](const json& j, const char* name) {
    return j.contains(name) && j[name].is_string() ? j[name].get<std::string>() : std::string();
  };
  for (const auto& [name, value] : now.items())
    if (name != "evaluation" && (!was.contains(name) || was[name] != value))
      return ": " + name + " " + (was.contains(name) ? was[name].dump() : std::string("none")) +
             " in the checkpoint, " + value.dump() + " now";
  for (const auto& [name, value] : was.items())
    if (name != "evaluation" && !now.contains(name))
      return ": " + name + " " + value.dump() + " in the checkpoint, none now";
  const std::string keys = util::keyDifference(text(was, "evaluation"), text(now, "evaluation"));
  return keys.empty() ? "" : ": " + keys;
}

// A running restart's search, its noise handling's state and what consistency checks read of
// the search: restored here (and so checked) before any trial.
struct SearchFacts {
  std::optional<double> fitness;
  std::optional<std::size_t> generations;
};
SearchFacts readSearch(const json& holder, RestartState& r, const TuningSettings& s,
                       const SearchBox& box) {
  const auto n = box.lower.size();
  r.search = holder.at("search").get<std::string>();
  SearchFacts facts;
  // the settings matched, so the search must be this run's: its size, its lambda, its box
  // (compared by restore() before it allocates anything the state's sizes ask for)
  if (s.optimizer == OptimizerKind::Cma) {
    const ElitistCmaEs cma = ElitistCmaEs::restore(r.search, static_cast<int>(n), s.lambda);
    facts.fitness = cma.parentFitness();
    facts.generations = cma.generation();
  } else {
    const MonteCarloSearch mc = MonteCarloSearch::restore(r.search, box.lower, box.upper, s.lambda);
    if (!mc.hasBest())
      throw std::runtime_error("the Monte Carlo state has no best after a generation");
    facts.fitness = mc.bestFitness();
  }
  if (pools(s.noise_handling))
    r.incumbent = poolFrom(holder.at("incumbent"));
  if (s.noise_handling == NoiseHandling::UhCmaEs)
    r.uncertain = {holder.at("uncertainty").at("s").get<double>(),
                   holder.at("uncertainty").at("level").get<double>()};
  return facts;
}

// Version 1: the finished restarts, then at most one running, the rest waiting.
std::vector<RestartState> restartsOfVersion1(const json& cp, const TuningSettings& s,
                                             const SearchBox& box) {
  const auto n = box.lower.size();
  const std::vector<LogRow> log = logFrom(cp.at("log"));
  std::vector<BestCandidate> finished;
  for (const auto& b : cp.at("restarts"))
    finished.push_back(bestFrom(b, n));
  const std::size_t restart = util::jsonInteger<std::size_t>(cp.at("restart"));
  const std::size_t evals = util::jsonInteger<std::size_t>(cp.at("evaluations"));
  if (restart > s.restarts || evals > s.evaluations || finished.size() != restart)
    throw std::runtime_error("restart or evaluation counts beyond the run's budget");
  if (cp.contains("current") != cp.contains("search"))
    throw std::runtime_error("a search without its current best, or a best without its search");
  std::vector<RestartState> out(s.restarts);
  SearchFacts facts;
  if (cp.contains("current")) {
    out.at(restart).phase = Phase::Running;
    out[restart].best = bestFrom(cp.at("current"), n);
    out[restart].evaluations = evals;
    facts = readSearch(cp, out[restart], s, box);
  }
  checkConsistent(
      {log, finished, restart, evals, cp.contains("current") ? &out[restart].best : nullptr,
       facts.fitness, facts.generations},
      s, box);
  for (std::size_t r = 0; r < restart; ++r) {
    out[r].phase = Phase::Finished;
    out[r].best = finished[r];
  }
  for (const LogRow& row : log)
    out.at(row.restart).log.push_back(row);
  return out;
}

// One restart of a version 2 checkpoint.
RestartState restartOfVersion2(const json& j, std::size_t r, const TuningSettings& s,
                               const SearchBox& box) {
  const auto n = box.lower.size();
  RestartState state;
  const std::string phase = j.at("state").get<std::string>();
  if (phase == "waiting")
    return state;
  state.log = logFrom(j.at("log"));
  if (phase == "finished") {
    state.phase = Phase::Finished;
    state.best = bestFrom(j.at("best"), n);
    const std::vector<BestCandidate> bests{state.best};
    checkConsistent({state.log, bests, r + 1, 0, nullptr, {}, {}, r}, s, box);
  } else if (phase == "running") {
    state.phase = Phase::Running;
    state.best = bestFrom(j.at("current"), n);
    state.evaluations = util::jsonInteger<std::size_t>(j.at("evaluations"));
    if (state.evaluations > s.evaluations)
      throw std::runtime_error("evaluation counts beyond the run's budget");
    const SearchFacts facts = readSearch(j, state, s, box);
    checkConsistent(
        {state.log, {}, r, state.evaluations, &state.best, facts.fitness, facts.generations, r}, s,
        box);
  } else {
    throw std::runtime_error("\"" + phase + "\", not waiting, running or finished");
  }
  return state;
}

// Version 2: each restart on its own.
std::vector<RestartState> restartsOfVersion2(const json& cp, const TuningSettings& s,
                                             const SearchBox& box) {
  const json& all = cp.at("restarts");
  if (!all.is_array() || all.size() != s.restarts)
    throw std::runtime_error("not one entry for each of the " + std::to_string(s.restarts) +
                             " restarts");
  std::vector<RestartState> out(s.restarts);
  for (std::size_t r = 0; r < s.restarts; ++r)
    try {
      out[r] = restartOfVersion2(all.at(r), r, s, box);
    } catch (const std::exception& e) {
      throw std::runtime_error("restart " + std::to_string(r + 1) + ": " + e.what());
    }
  return out;
}

// What version 1 can hold: restarts finished, then at most one running, then waiting ones.
bool oneAtATime(const std::vector<RestartState>& restarts) {
  std::size_t r = 0;
  while (r < restarts.size() && restarts[r].phase == Phase::Finished)
    ++r;
  if (r < restarts.size() && restarts[r].phase == Phase::Running)
    ++r;
  for (; r < restarts.size(); ++r)
    if (restarts[r].phase != Phase::Waiting)
      return false;
  return true;
}

void putSearch(json& j, const RestartState& r, const TuningSettings& s) {
  j["search"] = r.search;
  j["current"] = toJson(r.best);
  if (pools(s.noise_handling))
    j["incumbent"] = toJson(r.incumbent);
  if (s.noise_handling == NoiseHandling::UhCmaEs)
    j["uncertainty"] = {{"s", r.uncertain.s}, {"level", r.uncertain.level}};
}

json version1(const json& settings, const std::vector<RestartState>& restarts,
              const TuningSettings& s) {
  std::size_t restart = 0;
  while (restart < restarts.size() && restarts[restart].phase == Phase::Finished)
    ++restart;
  const RestartState* running =
      restart < restarts.size() && restarts[restart].phase == Phase::Running ? &restarts[restart]
                                                                             : nullptr;
  json cp = {{"version", 1},
             {"settings", settings},
             {"restart", restart},
             {"evaluations", running ? running->evaluations : 0}};
  std::vector<LogRow> log;
  json done = json::array();
  for (std::size_t r = 0; r < restart; ++r) {
    log.insert(log.end(), restarts[r].log.begin(), restarts[r].log.end());
    done.push_back(toJson(restarts[r].best));
  }
  if (running) {
    log.insert(log.end(), running->log.begin(), running->log.end());
    putSearch(cp, *running, s);
  }
  cp["log"] = toJson(log);
  cp["restarts"] = done;
  return cp;
}

json version2(const json& settings, const std::vector<RestartState>& restarts,
              const TuningSettings& s) {
  json all = json::array();
  for (const RestartState& r : restarts) {
    json j;
    if (r.phase == Phase::Waiting) {
      j["state"] = "waiting";
    } else if (r.phase == Phase::Finished) {
      j = {{"state", "finished"}, {"log", toJson(r.log)}, {"best", toJson(r.best)}};
    } else {
      j = {{"state", "running"}, {"log", toJson(r.log)}, {"evaluations", r.evaluations}};
      putSearch(j, r, s);
    }
    all.push_back(j);
  }
  return {{"version", 2}, {"settings", settings}, {"restarts", all}};
}

}  // namespace

json settingsJson(const TuningSettings& s, const SearchBox& box) {
  json j = {{"optimizer", s.optimizer == OptimizerKind::Cma ? "cma" : "mc"},
            {"lambda", s.lambda},
            {"evaluations", s.evaluations},
            {"restarts", s.restarts},
            {"seed", s.seed},
            {"scenarios", s.scenarios},
            {"grasp", s.grasp},
            {"sigma0", s.sigma0},
            {"lower", toJson(box.lower)},
            {"upper", toJson(box.upper)}};
  // Absent when empty, so that a checkpoint written before the key existed by a run with
  // default trial settings still resumes.
  if (!s.evaluation_key.empty())
    j["evaluation"] = s.evaluation_key;
  // absent when gamma or off, as for checkpoints written before they existed
  if (s.objective != Objective::Gamma)
    j["objective"] = objectiveName(s.objective);
  if (s.noise_handling == NoiseHandling::Reevaluate)
    j["reevaluate"] = true;
  else if (s.noise_handling != NoiseHandling::None) {
    j["noise_handling"] = noiseHandlingName(s.noise_handling);
    NoiseHandlingSettings h = s.handling;
    for (const util::Parameter& p : h.parameters())
      j["noise_settings"][p.name] = p.value();
  }
  return j;
}

CheckpointFile checkpointFile(const TuningSettings& s) {
  return {s.checkpoint, "tune", "a run stopped before its first checkpoint leaves none"};
}

std::vector<RestartState> readCheckpoint(const TuningSettings& s, const SearchBox& box) {
  if (s.checkpoint.empty())
    throw util::InputError("--resume needs a checkpoint file");
  const CheckpointFile file = checkpointFile(s);
  const json cp = file.read();
  const json now = settingsJson(s, box);
  const int version = util::jsonInteger<int>(cp["version"]);
  if (version != 1 && version != 2)
    throw file.error("a tune checkpoint of version " + std::to_string(version) +
                     ", which this nidplan does not know (1 and 2)");
  if (!cp.contains("settings") || cp["settings"] != now)
    throw file.error("the checkpoint belongs to a run with other settings" +
                     settingsDifference(cp.value("settings", json()), now));
  try {
    return version == 1 ? restartsOfVersion1(cp, s, box) : restartsOfVersion2(cp, s, box);
  } catch (const util::InputError&) {
    throw;
  } catch (const std::exception& e) {  // right settings, but a damaged body
    throw file.error(std::string("damaged checkpoint: ") + e.what());
  }
}

json checkpointJson(const json& settings, const std::vector<RestartState>& restarts,
                    const TuningSettings& s) {
  return oneAtATime(restarts) ? version1(settings, restarts, s) : version2(settings, restarts, s);
}

}  // namespace nidplan::tuning::detail
