#pragma once
/// Lexical rules and limits shared by the designator parsers and printers.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace cutpour {

/// The symbol rule, for messages.
inline constexpr std::string_view kSymbolRule =
    "a lowercase letter, then lowercase letters, digits, '-', '_' or '.'";

/// Deepest nesting of designators and lists that the parsers accept.
inline constexpr int kMaxDesignatorDepth = 64;
/// Largest designator text that the parsers accept, in bytes.
inline constexpr std::size_t kMaxDesignatorBytes = std::size_t{1} << 24;

/// `text` made printable on one line for an error message: control and non-ASCII bytes as
/// \xNN, at most about 40 characters (then "...").
std::string quote_for_message(std::string_view text);

/// Why `text` cannot be a designator string (invalid UTF-8, or a control character other than
/// newline and tab), or nullopt if it can.
std::optional<std::string> text_problem(std::string_view text);

}  // namespace cutpour
