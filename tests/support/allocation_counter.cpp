#include "tests/support/allocation_counter.hpp"

#include <cerrno>
#include <cstdlib>
#include <malloc.h>
#include <new>

// See the header for the two ways of counting and when each applies.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define UVMS_SANITIZER_OWNS_HEAP 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define UVMS_SANITIZER_OWNS_HEAP 1
#endif
#endif
#ifndef UVMS_SANITIZER_OWNS_HEAP
#define UVMS_SANITIZER_OWNS_HEAP 0
#endif

namespace {
// Zero-initialised, so reading it needs no TLS initialisation (which could
// itself allocate) even inside malloc.
thread_local std::size_t g_allocations = 0;
}  // namespace

namespace uvms::testing {
std::size_t allocationCount() noexcept {
  return g_allocations;
}
}  // namespace uvms::testing

#if UVMS_SANITIZER_OWNS_HEAP

extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void* p,
                                                                             std::size_t size),
                                                         void (*free_hook)(const volatile void* p));

namespace {
void countAllocation(const volatile void*, std::size_t) {
  ++g_allocations;
}
void ignoreFree(const volatile void*) {}

// Installed during static initialisation, before any test runs.
struct SanitizerHook {
  SanitizerHook() noexcept {
    if (__sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree) == 0) {
      std::abort();
    }
  }
} const g_sanitizer_hook;
}  // namespace

#else  // glibc owns the heap: interpose it.

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* p, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void* __libc_valloc(std::size_t size) noexcept;
void* __libc_pvalloc(std::size_t size) noexcept;

void* malloc(std::size_t size) noexcept {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  ++g_allocations;
  return __libc_realloc(p, size);
}
void* reallocarray(void* p, std::size_t count, std::size_t size) noexcept {
  ++g_allocations;
  std::size_t bytes = 0;
  if (__builtin_mul_overflow(count, size, &bytes)) {
    errno = ENOMEM;
    return nullptr;
  }
  return __libc_realloc(p, bytes);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  ++g_allocations;
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) {
    return EINVAL;
  }
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) {
    return ENOMEM;
  }
  *out = p;
  return 0;
}
void* valloc(std::size_t size) noexcept {
  ++g_allocations;
  return __libc_valloc(size);
}
void* pvalloc(std::size_t size) noexcept {
  ++g_allocations;
  return __libc_pvalloc(size);
}
}  // extern "C"

namespace {
// One counted call per operator new, whatever its form: the C functions above
// are bypassed so that a new is not counted twice.
void* newMemory(std::size_t size, std::size_t alignment) {
  ++g_allocations;
  if (size == 0) {
    size = 1;
  }
  for (;;) {
    void* p = alignment <= __STDCPP_DEFAULT_NEW_ALIGNMENT__ ? __libc_malloc(size)
                                                            : __libc_memalign(alignment, size);
    if (p != nullptr) {
      return p;
    }
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) {
      throw std::bad_alloc();
    }
    handler();
  }
}

void* newMemoryOrNull(std::size_t size, std::size_t alignment) noexcept {
  try {
    return newMemory(size, alignment);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

constexpr std::size_t kDefault = __STDCPP_DEFAULT_NEW_ALIGNMENT__;
}  // namespace

void* operator new(std::size_t size) {
  return newMemory(size, kDefault);
}
void* operator new[](std::size_t size) {
  return newMemory(size, kDefault);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return newMemoryOrNull(size, kDefault);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return newMemoryOrNull(size, kDefault);
}
void* operator new(std::size_t size, std::align_val_t al) {
  return newMemory(size, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t size, std::align_val_t al) {
  return newMemory(size, static_cast<std::size_t>(al));
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return newMemoryOrNull(size, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return newMemoryOrNull(size, static_cast<std::size_t>(al));
}

void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

#endif
