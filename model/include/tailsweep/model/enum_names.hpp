// One enum-to-string pattern for every enumeration of the project: an enum
// E with values 0, 1, ..., n-1 specialises EnumNames<E> with its n names
// (the spelling of specs, files and messages) next to its declaration;
// to_string, parse_enum, enum_count and accepted_names work from that.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace tailsweep {

/// Specialise as
///   template <> struct EnumNames<E> {
///     static constexpr std::array<std::string_view, n> names{"a", "b", ...};
///   };
/// names[i] being the name of the enumerator with value i.
template <class E>
struct EnumNames;

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires { EnumNames<E>::names; };

/// Number of enumerators of E.
template <NamedEnum E>
inline constexpr std::size_t enum_count = EnumNames<E>::names.size();

/// The names of E's enumerators, by value.
template <NamedEnum E>
constexpr std::span<const std::string_view> enum_names() {
  return EnumNames<E>::names;
}

/// The name of `e`; "unknown" for a value outside 0..n-1.
template <NamedEnum E>
constexpr std::string_view to_string(E e) {
  const auto i = static_cast<std::size_t>(e);
  return i < enum_count<E> ? EnumNames<E>::names[i] : std::string_view("unknown");
}

/// The enumerator named `name`; nullopt if none is.
template <NamedEnum E>
constexpr std::optional<E> parse_enum(std::string_view name) {
  for (std::size_t i = 0; i < enum_count<E>; ++i)
    if (EnumNames<E>::names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

/// The names quoted and comma separated, for messages: "\"a\", \"b\"".
template <NamedEnum E>
std::string accepted_names() {
  std::string s;
  for (std::string_view n : EnumNames<E>::names) s += (s.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  return s;
}

}  // namespace tailsweep
