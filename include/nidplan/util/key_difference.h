#pragma once
// What tells two run keys apart, for the message that refuses to resume a checkpoint.

#include <string>

namespace nidplan::util {

/// Keys are ';'-separated items ("physics 2;aico tolerance=0.01;inputs 3f2a..."), each naming
/// one thing the run's results depend on. Returns the first item of `now` the checkpoint's key
/// lacks and the first of the checkpoint's that `now` lacks, in words: "'aico tolerance=0.01'
/// in the checkpoint, 'aico tolerance=0.02' now", or "none in the checkpoint, 'physics 2' now"
/// for a side without one; empty when the keys hold the same items.
std::string keyDifference(const std::string& checkpoint, const std::string& now);

}  // namespace nidplan::util
