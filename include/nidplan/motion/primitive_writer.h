#pragma once
// Writing a tuned primitive file: the original file's text, comments and layout kept, with
// the primitive's current precision values written into its `precision:` entries (what
// `nidplan tune` produces from the best candidate alpha).

#include <string>

#include "nidplan/motion/motion_primitive.h"

namespace nidplan::motion {

/// The text of primitive.file() with every tunable precision set to its current value, and
/// the paths of `domain:` and `scenarios:` made relative to `folder`, where the text is to be
/// saved. util::IoError if the file cannot be read; util::InputError if a tunable precision
/// has no `FIELD: value` entry in its task's `precision:` map.
std::string tunedPrimitiveText(const MotionPrimitive& primitive, const std::string& folder);

}  // namespace nidplan::motion
