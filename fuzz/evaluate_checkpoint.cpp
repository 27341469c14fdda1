// An evaluate checkpoint, as `evaluate --resume` reads it before any trial
// (tuning::resumedNoiseLevels). The evaluation it is compared with takes the input's own key
// when it has one (so that mutations reach the levels), its noise levels from the key's
// "noise FROM:TO:STEP" and its runs per level from the key's "samples N" (one scenario).
#include <regex>

#include "checkpoint_file.h"
#include "nidplan/tuning/noise_evaluation.h"

namespace {

// The value after `name ` in a key's ";"-separated words, or `otherwise`.
std::string keyWord(const std::string& key, const std::string& name, const std::string& otherwise) {
  const std::regex word("(^|;)" + name + " ([^;]*)");
  std::smatch m;
  return std::regex_search(key, m, word) ? m[2].str() : otherwise;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = nidplan::fuzz::text(data, size);
  nidplan::fuzz::expectOnlyInputErrors([&] {
    const std::string key = nidplan::fuzz::ownKey(text);
    const std::string range = keyWord(key, "noise", "0:0.2:0.05");
    const std::string samples = keyWord(key, "samples", "1");
    const std::size_t runs = samples.size() < 6 &&
                                     samples.find_first_not_of("0123456789") == std::string::npos &&
                                     !samples.empty()
                                 ? std::stoul(samples)
                                 : 1;
    const std::string file = nidplan::fuzz::writeInputFile("checkpoint-evaluate.json", text);
    nidplan::tuning::resumedNoiseLevels(std::filesystem::path(file).parent_path().string(), key,
                                        nidplan::tuning::noiseLevels(range), runs, range);
  });
  return 0;
}
