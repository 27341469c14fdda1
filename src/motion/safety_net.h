#pragma once
// The wall-clock limits behind the budgets of collision checks (OmplOptions::time_limit) are
// safety nets against a search that would not end: they must never decide a search that the
// budget decides in a plain build. Code built with a sanitizer runs tens of times slower (an
// RRTConnect grasp stretch of 0.3 s in Release took over 30 s under ASan and UBSan on a loaded
// machine), so such builds read the clock slowed down by this factor.

namespace nidplan::motion::detail {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kSafetyNetSlowdown = 100.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr double kSafetyNetSlowdown = 100.0;
#else
constexpr double kSafetyNetSlowdown = 1.0;
#endif
#else
constexpr double kSafetyNetSlowdown = 1.0;
#endif

}  // namespace nidplan::motion::detail
