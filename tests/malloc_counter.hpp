// Counts the calls to malloc (operator new and Eigen's allocator both go through it), for the tests
// that a loop allocates nothing per step: g_malloc_calls, when RCAC_COUNT_MALLOC is defined.
// Include it in one translation unit of a test executable: it defines malloc.
#pragma once

#include <cstddef>

// AddressSanitizer replaces malloc itself: g++ says so by __SANITIZE_ADDRESS__, clang++ by
// __has_feature(address_sanitizer). Interposing malloc under it breaks the sanitizer's start-up.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RCAC_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define RCAC_UNDER_ASAN 1
#endif
#if defined(__GLIBC__) && !defined(RCAC_UNDER_ASAN)
// Count calls to malloc (operator new and Eigen's allocator both go through it) to check that the
// closed loop allocates nothing per sample. glibc only: the interposed malloc forwards to glibc's.
extern "C" void* __libc_malloc(size_t);
static long g_malloc_calls = 0;
extern "C" void* malloc(size_t n) {
  ++g_malloc_calls;
  return __libc_malloc(n);
}
#define RCAC_COUNT_MALLOC 1
#endif
