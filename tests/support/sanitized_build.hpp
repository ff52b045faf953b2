#pragma once
// Whether this test executable is a sanitizer build (CI's asan and tsan stages). A few property
// tests that sweep many large cases run only their smaller cases there, where each costs 10-30x
// (TimingFineLimit.PresetsMeetTheLimitEverywhereTrusted took 105 s under ASan against 2 s in
// Release): the sanitizers still see every code path, the Release suite runs every case.

namespace test_support {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace test_support
