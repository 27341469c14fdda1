#pragma once
// Loading a problem from libPRADA's four files.

#include <string>
#include <vector>

#include "nidplan/relational/domain.h"

namespace nidplan::relational::io {

struct DomainFiles {
  std::string symbols;
  std::string rules;
  std::string state;
  std::string reward;
  /// The numbered objects' names (io/object_numbers.h): read first when it exists, so that
  /// numbered files speak in names; empty or missing for a folder without it.
  std::string objects;

  /// DIR/symbols.dat, DIR/rules.dat, DIR/state.dat, DIR/reward.dat, DIR/objects.dat.
  static DomainFiles inFolder(const std::string& dir);
};

/// Reads the objects' names (if there are any), symbols, state (which defines the objects when
/// there are no names), then adds `more_objects` (`run`: the world's; those the files lack, in
/// order, after the state's), and reads rules and reward: a goal may name an object the state
/// file does not. Rules and goal
/// may only name objects the state has, the names file, or more_objects. Throws util::InputError /
/// util::IoError.
Domain loadDomain(const DomainFiles& files, const std::vector<std::string>& more_objects = {});

/// Whether `files` has an objects file that exists (what loadDomain reads).
bool hasObjectNames(const DomainFiles& files);

}  // namespace nidplan::relational::io
