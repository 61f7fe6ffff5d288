// The alternatives of a std::variant as gtest's type list, for typed tests that run over
// every plug-in of a registry (ForceLaw, Boundary): VariantTypes<ForceLaw>.
#pragma once

#include <gtest/gtest.h>

#include <variant>

namespace rdem::support {

template <class V>
struct VariantTypesOf;
template <class... Alternatives>
struct VariantTypesOf<std::variant<Alternatives...>> {
  using type = ::testing::Types<Alternatives...>;
};

template <class V>
using VariantTypes = typename VariantTypesOf<V>::type;

}  // namespace rdem::support
