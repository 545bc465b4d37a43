// An overloaded visitor for std::visit over the model's variants:
//   std::visit(Visit{[](const Sphere&) {...}, [](const Plane&) {...}}, shape)
#pragma once

namespace cc {

template <class... F>
struct Visit : F... {
    using F::operator()...;
};
// Clang 14 (the fuzz preset) does not deduce an aggregate's template arguments by itself.
template <class... F>
Visit(F...) -> Visit<F...>;

}  // namespace cc
