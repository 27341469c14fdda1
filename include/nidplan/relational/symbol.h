#pragma once
// Symbols: the predicates, functions and actions of a relational domain, primitive or derived
// (libPRADA's symbol kinds; docs/formats.md, "Symbols").

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nidplan/util/error.h"

namespace nidplan::relational {

using SymbolId = std::uint16_t;
// Arguments of a symbol: up to 4 at the full object range; up to kMaxArity with fewer objects
// (literal.h, maxObjectsForArity).
constexpr int kMaxArity = 8;
constexpr int kMaxVariables = 12;
// Symbol ids take 12 bits of a ground atom (literal.h).
constexpr int kMaxSymbols = 1 << 12;

enum class SymbolKind {
  Action,
  Primitive,
  Conjunction,         // <-- [All|Ex VARS] lit lit ...
  TransClosure,        // <-- + base
  Count,               // <-- Num VARS lit lit ...
  Avg,                 // <-- Avg base
  Max,                 // <-- Max base
  Sum,                 // <-- Sum base
  FunctionChange,      // read and written back, not evaluated
  FunctionReward,      // read and written back, not evaluated
  FunctionDifference,  // read and written back, not evaluated
};

enum class RangeKind { Binary, IntegerSet, Integers, Reals };

const char* toString(SymbolKind k);
const char* toString(RangeKind k);
std::optional<SymbolKind> symbolKindFromString(const std::string& s);
std::optional<RangeKind> rangeKindFromString(const std::string& s);

struct Literal;  // literal.h

/// How a derived symbol is computed. The symbol's own arguments are the variables
/// 0 .. arity-1 (X, Y, ... in the files); the other variables of `body` are quantified.
struct Definition {
  enum class Quantifier { Exists, ForAll };
  Quantifier quantifier = Quantifier::Exists;
  std::vector<int> quantified;              // variables listed after All/Ex/Num
  std::vector<Literal> body;                // conjunction and count
  SymbolId base = 0;                        // transclosure, sum, avg, max
  std::string text;                         // the definition as written, for kinds not evaluated
  std::vector<std::string> variable_names;  // by number, as written
};

struct Symbol {
  std::string name;
  int arity = 0;
  SymbolKind kind = SymbolKind::Primitive;
  RangeKind range = RangeKind::Binary;
  std::vector<int> values;             // IntegerSet only
  std::vector<Definition> definition;  // 0 or 1 entries (a vector: Literal is incomplete here)
  util::SourceLocation where;          // where it was declared

  bool isBinary() const { return range == RangeKind::Binary; }
  bool isAction() const { return kind == SymbolKind::Action; }
  bool isDerived() const { return kind != SymbolKind::Action && kind != SymbolKind::Primitive; }
  /// Derived kinds nidplan computes; the others are only carried through files.
  bool isEvaluated() const;
  const Definition& def() const { return definition.front(); }
};

/// Same declaration and definition (not the source location).
bool operator==(const Symbol& a, const Symbol& b);

class SymbolTable {
 public:
  /// Adds a symbol; InputError (at symbol.where) if the name is taken.
  SymbolId add(Symbol s);
  std::optional<SymbolId> find(const std::string& name) const;
  const Symbol& operator[](SymbolId id) const { return symbols_[id]; }
  Symbol& operator[](SymbolId id) { return symbols_[id]; }
  std::size_t size() const { return symbols_.size(); }
  const std::vector<Symbol>& all() const { return symbols_; }

  /// Derived symbols in an order in which each comes after the symbols it is computed from.
  const std::vector<SymbolId>& derivationOrder() const { return derivation_order_; }
  /// Computes derivationOrder(); InputError if definitions are cyclic.
  void finalize();

 private:
  std::vector<Symbol> symbols_;
  std::vector<SymbolId> derivation_order_;
};

/// The built-in action of the default rule, written `default()` in rule files.
constexpr const char* kDefaultActionName = "default";

}  // namespace nidplan::relational
