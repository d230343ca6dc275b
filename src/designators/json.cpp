#include "cutpour/designators/json.hpp"

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cutpour/designators/text.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {

namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw InputError(fmt::format("designator: {}: {}", path, message));
}

SourcePos pos_of(std::string_view text, std::size_t offset) {
  SourcePos pos{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      pos.column = 1;
    } else {
      ++pos.column;
    }
  }
  return pos;
}

// nlohmann builds the whole tree before we can count depth; refuse deep nesting first.
void check_nesting(std::string_view text) {
  constexpr int kLimit = 2 * kMaxDesignatorDepth + 2;
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kLimit) {
        throw InputError(fmt::format("{}nesting deeper than {} designators and lists",
                                     error_prefix(pos_of(text, i)), kMaxDesignatorDepth));
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// nlohmann's message without its "[json.exception...] parse error at line L, column C: ".
std::string reason(const std::string& what) {
  std::size_t start = what.find("] ");
  start = start == std::string::npos ? 0 : start + 2;
  const std::size_t column = what.find("column", start);
  if (column != std::string::npos) {
    const std::size_t colon = what.find(": ", column);
    if (colon != std::string::npos) start = colon + 2;
  }
  std::string out = what.substr(start);
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

Designator designator(const Json& j, const std::string& path, int depth);

Value value(const Json& j, const std::string& path, int depth) {
  if (j.is_number()) return Value(j.get<double>());
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (!is_symbol(s)) {
      fail(path, fmt::format("\"{}\" is not a symbol ({}); write {{\"string\": ...}} for text",
                             quote_for_message(s), kSymbolRule));
    }
    return Value(Symbol{s});
  }
  if (j.is_array()) {
    if (depth + 1 > kMaxDesignatorDepth) {
      fail(path, fmt::format("nesting deeper than {} designators and lists", kMaxDesignatorDepth));
    }
    ValueList items;
    for (std::size_t i = 0; i < j.size(); ++i) {
      items.push_back(value(j[i], fmt::format("{}[{}]", path, i), depth + 1));
    }
    return Value(std::move(items));
  }
  if (j.is_object() && (j.contains("an") || j.contains("a"))) {
    return Value(designator(j, path, depth + 1));
  }
  if (j.is_object() && j.size() == 1 && j.contains("string") && j["string"].is_string()) {
    const auto& text = j["string"].get_ref<const std::string&>();
    if (auto problem = text_problem(text)) fail(path, "string " + *problem);
    return Value::string(text);
  }
  if (j.is_object()) {
    fail(path,
         "an object must be a designator (with an \"an\" or \"a\" key) or a string "
         "{\"string\": \"text\"}");
  }
  fail(path, fmt::format("{} is not a designator value (use a symbol, number, string, list or "
                         "designator)",
                         j.is_null() ? "null" : "a boolean"));
}

Designator designator(const Json& j, const std::string& path, int depth) {
  if (depth > kMaxDesignatorDepth) {
    fail(path, fmt::format("nesting deeper than {} designators and lists", kMaxDesignatorDepth));
  }
  if (!j.is_object()) fail(path, "expected a designator object such as {\"an\": \"object\", ...}");
  if (j.contains("an") && j.contains("a")) fail(path, "give either \"an\" or \"a\", not both");
  const char* art = j.contains("an") ? "an" : "a";
  if (!j.contains(art)) fail(path, "a designator needs an \"an\" or \"a\" key naming its kind");
  const Json& kind_json = j[art];
  const auto kind = kind_json.is_string() ? kind_from_name(kind_json.get_ref<const std::string&>())
                                          : std::nullopt;
  if (!kind) {
    fail(path + "." + art,
         fmt::format("expected a kind (object, action, location or motion), "
                     "got {}",
                     quote_for_message(kind_json.dump(-1, ' ', false,
                                                      nlohmann::json::error_handler_t::replace))));
  }
  std::vector<Property> props;
  for (const auto& [key, v] : j.items()) {
    if (key == art) continue;
    const std::string key_path = path + "." + key;
    if (!is_symbol(key)) {
      fail(key_path, fmt::format("property key '{}' is not a symbol ({})", quote_for_message(key),
                                 kSymbolRule));
    }
    props.push_back(Property{key, value(v, key_path, depth), {}});
  }
  if (*kind != Kind::Location && !j.contains("type") &&
      !(*kind == Kind::Object && j.contains("name"))) {
    fail(path, fmt::format("{} designator has no \"type\"{}", kind_name(*kind),
                           *kind == Kind::Object ? " and no \"name\"" : ""));
  }
  if (j.contains("type") && !j["type"].is_string()) fail(path + ".type", "type must be a symbol");
  return Designator::make(*kind, std::move(props));
}

}  // namespace

Designator from_json(const nlohmann::ordered_json& j) {
  return designator(j, "$", 1);
}

Designator parse_json(std::string_view text) {
  if (text.size() > kMaxDesignatorBytes) {
    throw InputError(fmt::format("designator: input is {} bytes; the limit is {}", text.size(),
                                 kMaxDesignatorBytes));
  }
  check_nesting(text);
  // A key given twice in one object is refused: the parser alone would keep one of them.
  std::vector<std::set<std::string>> keys;  // per open object
  const auto no_duplicates = [&](int, Json::parse_event_t event, Json& parsed) {
    using Event = Json::parse_event_t;
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end) keys.pop_back();
    if (event == Event::key && !keys.back().insert(parsed.get<std::string>()).second)
      throw InputError(fmt::format("designator: duplicate key \"{}\" in a JSON object",
                                   parsed.get<std::string>()));
    return true;
  };
  Json j;
  try {
    j = Json::parse(text, no_duplicates);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(fmt::format("{}{}", error_prefix(pos_of(text, offset)), reason(e.what())));
  } catch (const nlohmann::json::exception& e) {
    // Such as "number overflow parsing '1e999'": no byte offset, so the quoted text is found.
    const std::string why = reason(e.what());
    const std::size_t open = why.find('\''), close = why.rfind('\'');
    const std::size_t at =
        open < close ? text.find(why.substr(open + 1, close - open - 1)) : std::string_view::npos;
    if (at != std::string_view::npos)
      throw InputError(fmt::format("{}{}", error_prefix(pos_of(text, at)), why));
    throw InputError(fmt::format("designator: {}", why));
  }
  return from_json(j);
}

nlohmann::ordered_json to_json(const Value& v) {
  if (v.is_symbol()) return v.as_symbol();
  if (v.is_number()) {
    const double x = v.as_number();
    constexpr double kExact = 9007199254740992.0;  // 2^53
    const bool negative_zero = x == 0 && std::signbit(x);
    if (std::trunc(x) == x && std::fabs(x) <= kExact && !negative_zero) {
      return static_cast<std::int64_t>(x);
    }
    return x;
  }
  if (v.is_string()) return Json{{"string", v.as_string()}};
  if (v.is_designator()) return to_json(v.as_designator());
  Json out = Json::array();
  for (const Value& item : v.as_list()) out.push_back(to_json(item));
  return out;
}

nlohmann::ordered_json to_json(const Designator& d) {
  Json out = Json::object();
  out[std::string(article(d.kind()))] = std::string(kind_name(d.kind()));
  for (const Property& p : d) out[p.key] = to_json(p.value);
  return out;
}

std::string to_json_text(const Designator& d, int indent) {
  return to_json(d).dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace cutpour
