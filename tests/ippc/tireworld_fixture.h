#pragma once
// Triangle tireworld p01 read and converted once, shared by the IPPC tests.

#include <string>
#include <vector>

#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "support/ippc_problems.h"

namespace nidplan::ippc_test {

// tests that use it begin with NIDPLAN_SKIP_WITHOUT_IPPC()
const std::string kP01 = nidplan::testing::ippcFile("ippc2008/triangle-tireworld/p01.pddl");

struct Tireworld {
  relational::io::ppddl::Domain ppddl;
  relational::io::ConvertedProblem problem;
  Tireworld() {
    auto [d, p] = relational::io::ppddl::readPpddl(kP01, "");
    ppddl = d;
    problem = relational::io::convertToNid(d, p);
  }
  relational::GroundAtom atom(const std::string& sym, const std::string& arg = "") const {
    const auto& dom = problem.domain;
    std::vector<relational::ObjectIndex> args;
    if (!arg.empty())
      args.push_back(*dom.objects.find(arg));
    return relational::makeAtom(*dom.symbols.find(sym), args.data(), static_cast<int>(args.size()));
  }
  relational::GroundAction action(const std::string& sym,
                                  const std::vector<std::string>& args) const {
    relational::GroundAction a;
    a.symbol = *problem.domain.symbols.find(sym);
    a.arity = static_cast<std::uint8_t>(args.size());
    for (std::size_t k = 0; k < args.size(); ++k)
      a.args[k] = *problem.domain.objects.find(args[k]);
    return a;
  }
};

const Tireworld& tireworld() {
  static const Tireworld t;
  return t;
}

}  // namespace nidplan::ippc_test
