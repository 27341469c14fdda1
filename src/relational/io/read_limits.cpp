#include "nidplan/relational/io/read_limits.h"

namespace nidplan::relational::io {

std::string beyondBoundMessage(std::size_t bound, const std::string& what,
                               const std::string& setting) {
  return "more than " + std::to_string(bound) + " " + what +
         ": refused before it fills the memory (the bound is " + setting + ")";
}

}  // namespace nidplan::relational::io
