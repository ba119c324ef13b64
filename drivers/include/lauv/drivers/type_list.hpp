// A compile-time list of types, for the catalogues (device_catalogue.hpp):
// code that must do something for every device or stream iterates the list
// instead of naming each one.
#pragma once

#include <cstddef>
#include <type_traits>

namespace lauv::drivers {

template <class... T>
struct TypeList {
  static constexpr std::size_t size = sizeof...(T);
};

/// Calls f(std::type_identity<T>{}) for each T of the list, in order.
template <class... T, class F>
constexpr void for_each_type(TypeList<T...>, F&& f) {
  (f(std::type_identity<T>{}), ...);
}

template <class A, class B>
struct Concat;
template <class... A, class... B>
struct Concat<TypeList<A...>, TypeList<B...>> {
  using type = TypeList<A..., B...>;
};
template <class A, class B>
using concat_t = typename Concat<A, B>::type;

/// Index of the first entry whose Message is M (the list's size if none).
template <class M, class... T>
constexpr std::size_t index_of_message(TypeList<T...>) {
  constexpr bool match[] = {std::is_same_v<typename T::Message, M>..., false};
  std::size_t i = 0;
  while (i < sizeof...(T) && !match[i])
    ++i;
  return i;
}

/// True if no two entries have the same Message.
template <class... T>
constexpr bool unique_messages(TypeList<T...> list) {
  std::size_t i = 0;
  bool unique = true;
  ((unique = unique && index_of_message<typename T::Message>(list) == i++), ...);
  return unique;
}

/// The largest sizeof(Message) and alignof(Message) of the list.
template <class... T>
constexpr std::size_t max_message_size(TypeList<T...>) {
  std::size_t n = 0;
  ((n = sizeof(typename T::Message) > n ? sizeof(typename T::Message) : n), ...);
  return n;
}
template <class... T>
constexpr std::size_t max_message_align(TypeList<T...>) {
  std::size_t n = 1;
  ((n = alignof(typename T::Message) > n ? alignof(typename T::Message) : n), ...);
  return n;
}

}  // namespace lauv::drivers
