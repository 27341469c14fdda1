#pragma once
// Loading a problem from libPRADA's four files.

#include <string>

#include "nidplan/relational/domain.h"

namespace nidplan::relational::io {

struct DomainFiles {
  std::string symbols;
  std::string rules;
  std::string state;
  std::string reward;

  /// DIR/symbols.dat, DIR/rules.dat, DIR/state.dat, DIR/reward.dat.
  static DomainFiles inFolder(const std::string& dir);
};

/// Reads symbols, state (which defines the objects), rules and reward, in that order. Rules and
/// goal may only name objects the state has. Throws util::InputError / util::IoError.
Domain loadDomain(const DomainFiles& files);

}  // namespace nidplan::relational::io
