#pragma once
/// The names of an enum's values, as they appear in files, logs and designators: one table per
/// enum, listing every value once in the enum's order, looked up both ways.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace cutpour {

template <typename Enum, std::size_t N>
struct EnumNames {
  std::array<std::pair<Enum, std::string_view>, N> entries;

  /// Entry i is the value i: checked at compile time by each table's static_assert, so a name
  /// is found by index and a value left out or listed twice does not build.
  constexpr bool complete() const {
    for (std::size_t i = 0; i < N; ++i)
      if (static_cast<std::size_t>(entries[i].first) != i || entries[i].second.empty())
        return false;
    return true;
  }
  constexpr std::string_view name(Enum value) const {
    return entries[static_cast<std::size_t>(value)].second;
  }
  constexpr std::optional<Enum> value(std::string_view name) const {
    for (const auto& [v, n] : entries)
      if (n == name) return v;
    return std::nullopt;
  }
  /// "a, b or c", for error messages.
  std::string list() const {
    std::string text;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) text += i + 1 == N ? " or " : ", ";
      text += entries[i].second;
    }
    return text;
  }
};

/// A table whose last entry is the enum's last value: `Last` must be that value, so an enum
/// that grows without its table fails to build.
template <auto Last, typename Enum = decltype(Last), std::size_t N>
constexpr EnumNames<Enum, N> enum_names(const std::pair<Enum, std::string_view> (&entries)[N]) {
  static_assert(static_cast<std::size_t>(Last) + 1 == N, "a name for every value of the enum");
  EnumNames<Enum, N> table{};
  for (std::size_t i = 0; i < N; ++i) table.entries[i] = entries[i];
  return table;
}

}  // namespace cutpour
