#pragma once
// Enum <-> name tables: one constexpr table per enum, {name, value, another accepted
// spelling}; name_of() and parse_name() read it, names_of() lists it for help texts.
#include <optional>
#include <string>
#include <string_view>

namespace ftaudit {

template <class E>
struct EnumName {
  const char* name;
  E value;
  const char* alias = nullptr;  // also accepted on input, never printed
};

template <class E, std::size_t N>
std::string name_of(const EnumName<E> (&table)[N], E v) {
  for (const auto& c : table)
    if (c.value == v) return c.name;
  return "?";
}

template <class E, std::size_t N>
std::optional<E> parse_name(const EnumName<E> (&table)[N], std::string_view x) {
  for (const auto& c : table)
    if (x == c.name || (c.alias && x == c.alias)) return c.value;
  return std::nullopt;
}

/// "a | b | c"
template <class E, std::size_t N>
std::string names_of(const EnumName<E> (&table)[N]) {
  std::string n;
  for (const auto& c : table) n += (n.empty() ? "" : " | ") + std::string(c.name);
  return n;
}

}  // namespace ftaudit
