#pragma once
// libPRADA's four file kinds: symbols, rules, state and reward (goal), read and written
// in libPRADA's file formats. Readers throw util::InputError with FILE:LINE:COL and take a
// wider form than libPRADA does; writers return text in the form libPRADA's readers take, which
// reads back identically (rules up to their variables' names and the order of negated context
// literals, see libprada_form.h). writeState alone keeps nidplan's object list, for messages;
// state files are written by writePradaState.

#include <string>

#include "nidplan/relational/goal.h"
#include "nidplan/relational/io/read_limits.h"
#include "nidplan/relational/object.h"
#include "nidplan/relational/rule.h"
#include "nidplan/relational/state.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::relational::io {

/// What to do with an object name not yet in the object table.
enum class NewObjects { Add, Reject };

/// `file` names the text in error messages.
SymbolTable readSymbols(const std::string& text, const std::string& file);
std::string writeSymbols(const SymbolTable& symbols);

/// A file of more than `max_rules` rules is refused at the line of the first rule beyond them
/// (read_limits.h).
RuleSet readRules(const std::string& text, const std::string& file, const SymbolTable& symbols,
                  ObjectTable& objects, NewObjects policy = NewObjects::Add,
                  std::size_t max_rules = kMaxRules);
/// Each rule in the form libPRADA's reader takes (io/libprada_form.h: variables X Y Z V W U,
/// negated context literals last). A rule with more than six variables is written with its
/// own names, and a warning on stderr names it. Rules with conditional parts cannot be written:
/// util::InputError at the first such rule.
std::string writeRules(const RuleSet& rules, const SymbolTable& symbols,
                       const ObjectTable& objects);

/// The state with its derived symbols computed. Objects of an object list `[...]` come first.
/// `first_line`: the line number of the text's first line in `file` (for messages).
State readState(const std::string& text, const std::string& file, const SymbolTable& symbols,
                ObjectTable& objects, NewObjects policy = NewObjects::Add, int first_line = 1);
/// The object list and the primitive literals that hold (derived ones are recomputed on read):
/// nidplan's own form, for messages and for reading back with every object in its order.
std::string writeState(const State& state, const SymbolTable& symbols, const ObjectTable& objects);
/// The state file as libPRADA's planning reads it: the primitive literals that hold, on one
/// line, without the object list (its reader halts on one). The objects' order, and objects no
/// literal names, are kept by the objects file (io/object_numbers.h) where they matter.
std::string writePradaState(const State& state, const SymbolTable& symbols,
                            const ObjectTable& objects);
/// The primitive literals that hold, on one line (a state file's second line).
std::string writeStateLiterals(const State& state, const SymbolTable& symbols,
                               const ObjectTable& objects);
/// What changed from `before` to `after` in their primitive parts, as an outcome is written:
/// "inhand(a) -on(a table)" (sorted by atom), or "<no-change>".
std::string writeStateChange(const State& before, const State& after, const SymbolTable& symbols,
                             const ObjectTable& objects);

Goal readGoal(const std::string& text, const std::string& file, const SymbolTable& symbols,
              ObjectTable& objects, NewObjects policy = NewObjects::Reject);
std::string writeGoal(const Goal& goal, const SymbolTable& symbols, const ObjectTable& objects);

/// One literal, formatted as these files write it (for messages and logs).
std::string format(const Literal& lit, const SymbolTable& symbols, const ObjectTable& objects,
                   const std::vector<std::string>& variable_names = standardVariableNames());

}  // namespace nidplan::relational::io
