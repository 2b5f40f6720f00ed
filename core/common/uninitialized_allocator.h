#pragma once
// An allocator whose vectors leave new elements of trivial types
// uninitialized: resize() then costs neither a fill nor, for large buffers,
// a page fault per page that is never written. For buffers whose valid part
// is tracked elsewhere (a mixture grid's per-voxel counts), never for data
// that is read before it is written.
#include <memory>
#include <type_traits>

namespace openfab {

template <typename T>
class UninitializedAllocator : public std::allocator<T> {
 public:
  static_assert(std::is_trivially_default_constructible_v<T>);
  template <typename U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <typename U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}

  // Value-initialisation (what resize() asks for) becomes default-
  // initialisation; explicit values are still constructed.
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace openfab
