#include <fmt/format.h>

#include "cutpour/designators/sexpr.hpp"

namespace cutpour {

namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string compact(const Designator& d);

std::string compact(const Value& v) {
  if (v.is_symbol()) return v.as_symbol();
  if (v.is_number()) return fmt::format("{}", v.as_number());
  if (v.is_string()) return quoted(v.as_string());
  if (v.is_designator()) return compact(v.as_designator());
  std::string out = "(";
  for (const Value& item : v.as_list()) {
    if (out.size() > 1) out += ' ';
    out += compact(item);
  }
  return out + ")";
}

std::string compact(const Designator& d) {
  std::string out = fmt::format("({} {}", article(d.kind()), kind_name(d.kind()));
  for (const Property& p : d) out += fmt::format(" ({} {})", p.key, compact(p.value));
  return out + ")";
}

// `d` printed starting at column `column`, its properties indented to `indent`.
std::string pretty(const Designator& d, std::size_t column, std::size_t indent, std::size_t width) {
  std::string flat = compact(d);
  if (column + flat.size() <= width) return flat;
  std::string out = fmt::format("({} {}", article(d.kind()), kind_name(d.kind()));
  const std::string margin(indent + 2, ' ');
  for (const Property& p : d) {
    const std::string head = fmt::format("({} ", p.key);
    const std::string value =
        p.value.is_designator()
            ? pretty(p.value.as_designator(), margin.size() + head.size(), indent + 2, width)
            : compact(p.value);
    out += "\n" + margin + head + value + ")";
  }
  return out + ")";
}

}  // namespace

std::string to_sexpr(const Designator& d, SexprStyle style) {
  if (!style.pretty) return compact(d);
  return pretty(d, 0, 0, static_cast<std::size_t>(std::max(style.width, 1)));
}

std::string to_sexpr(const Value& v) {
  return compact(v);
}

}  // namespace cutpour
