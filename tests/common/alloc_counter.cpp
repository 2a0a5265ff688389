#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void __libc_free(void* ptr);
}

namespace {
thread_local bool g_active = false;
thread_local std::size_t g_count = 0;

inline void note() {
  if (g_active) ++g_count;
}
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* ptr, std::size_t size) {
  note();
  return __libc_realloc(ptr, size);
}
void free(void* ptr) { __libc_free(ptr); }
}

void* operator new(std::size_t size) {
  note();
  void* p = __libc_malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept {
  return operator new(size, t);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

namespace rpc::test {

AllocGuard::AllocGuard() : start_(g_count), was_active_(g_active) { g_active = true; }
AllocGuard::~AllocGuard() { g_active = was_active_; }
std::size_t AllocGuard::count() const { return g_count - start_; }
std::size_t counted_allocations() { return g_count; }

}  // namespace rpc::test
