#pragma once
// Which motion primitive executes which action of a relational domain (a primitive
// file names the action symbol it implements; that is the link between the two worlds), and
// how a ground action's objects bind the primitive's arguments.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/relational/domain.h"

namespace nidplan::agent {

class ActionPrimitives {
 public:
  /// util::InputError, at the primitive's file, for a primitive whose action the domain lacks
  /// or takes another number of arguments, whose outcome no rule of the action has (or that
  /// does not read), whose arguments lack a variable of the action in such a rule, and for two
  /// primitives of the same action. Primitives of actions that no rule is about are left out.
  ActionPrimitives(std::vector<motion::MotionPrimitive> primitives,
                   const relational::Domain& domain);

  /// The index in all() of an action symbol's primitive, if it has one.
  std::optional<std::size_t> indexOf(const std::string& action) const;
  const std::vector<motion::MotionPrimitive>& all() const { return primitives_; }
  /// The rules of the primitive's action that have its outcome: (rule index, that outcome read
  /// in the rule's variables), as sim::desiredRules gives them; parallel to all().
  const std::vector<std::pair<std::size_t, std::vector<relational::Literal>>>& desiredRules(
      std::size_t primitive) const {
    return desired_[primitive];
  }
  /// The domain's action symbols that rules are about and no primitive executes, sorted.
  std::vector<std::string> withoutPrimitive(const relational::Domain& domain) const;

  /// The primitive's arguments bound to the names of the ground action's objects through the
  /// variables of the action in its rule (the primitive names its arguments as the rule's
  /// variables, as a physics trial reads them): graspCylinder(a) binds X to a.
  std::map<std::string, std::string> bind(std::size_t primitive,
                                          const relational::GroundAction& action,
                                          const relational::Domain& domain) const;

 private:
  std::vector<motion::MotionPrimitive> primitives_;
  std::vector<std::vector<std::pair<std::size_t, std::vector<relational::Literal>>>> desired_;
};

}  // namespace nidplan::agent
