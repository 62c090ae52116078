#pragma once
/// \file sanitizers.h
/// Whether the tests run under AddressSanitizer (scripts/sanitize.sh). Its operator new
/// never throws: an allocation past a memory limit is its own report and exit status 1,
/// where a plain build throws std::bad_alloc. A reader's child process
/// (util/isolated_call.h) that runs out of memory then stops "without an answer": still one
/// line, but it cannot name the cause.

namespace skinpose::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

}  // namespace skinpose::test
