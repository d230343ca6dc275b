#include "cutpour/designators/designator.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "cutpour/designators/text.hpp"
#include "cutpour/enum_names.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {

namespace {

constexpr auto kKindNames = enum_names<Kind::Motion>({
    {Kind::Object, "object"},
    {Kind::Action, "action"},
    {Kind::Location, "location"},
    {Kind::Motion, "motion"},
});
static_assert(kKindNames.complete());

bool is_symbol_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
}

}  // namespace

std::string_view kind_name(Kind kind) {
  return kKindNames.name(kind);
}

std::optional<Kind> kind_from_name(std::string_view name) {
  return kKindNames.value(name);
}

std::string_view article(Kind kind) {
  return kind == Kind::Object || kind == Kind::Action ? "an" : "a";
}

std::string error_prefix(SourcePos pos) {
  if (pos.line <= 0) return "designator: ";
  return fmt::format("designator:{}:{}: ", pos.line, pos.column);
}

bool is_symbol(std::string_view text) {
  if (text.empty() || text[0] < 'a' || text[0] > 'z') return false;
  if (text == "a" || text == "an") return false;
  return std::all_of(text.begin(), text.end(), is_symbol_char);
}

// --- Value -------------------------------------------------------------------------------

Value::Value(Symbol symbol, SourcePos pos) : v_(std::move(symbol)), pos_(pos) {
  const std::string& name = std::get<Symbol>(v_).name;
  if (!cutpour::is_symbol(name)) {
    throw InputError(fmt::format("{}'{}' is not a symbol ({})", error_prefix(pos),
                                 quote_for_message(name), kSymbolRule));
  }
}

Value::Value(double number, SourcePos pos) : v_(number), pos_(pos) {}
Value::Value(Designator designator, SourcePos pos) : v_(std::move(designator)), pos_(pos) {}
Value::Value(ValueList list, SourcePos pos) : v_(std::move(list)), pos_(pos) {}

Value Value::string(std::string text, SourcePos pos) {
  if (auto problem = text_problem(text)) {
    throw InputError(fmt::format("{}string {}", error_prefix(pos), *problem));
  }
  return Value(String{std::move(text)}, pos);
}

Value Value::symbol(std::string name, SourcePos pos) {
  return Value(Symbol{std::move(name)}, pos);
}

const std::string& Value::as_symbol() const {
  CUTPOUR_ASSERT(is_symbol());
  return std::get<Symbol>(v_).name;
}

double Value::as_number() const {
  CUTPOUR_ASSERT(is_number());
  return std::get<double>(v_);
}

const std::string& Value::as_string() const {
  CUTPOUR_ASSERT(is_string());
  return std::get<String>(v_).text;
}

const Designator& Value::as_designator() const {
  CUTPOUR_ASSERT(is_designator());
  return std::get<Designator>(v_);
}

const ValueList& Value::as_list() const {
  CUTPOUR_ASSERT(is_list());
  return std::get<ValueList>(v_);
}

std::string Value::describe() const {
  if (is_symbol()) return fmt::format("the symbol {}", as_symbol());
  if (is_number()) return fmt::format("the number {}", as_number());
  if (is_string()) return fmt::format("the string \"{}\"", quote_for_message(as_string()));
  if (is_designator())
    return fmt::format("{} {} designator", article(as_designator().kind()),
                       kind_name(as_designator().kind()));
  return fmt::format("a list of {} values", as_list().size());
}

// --- Designator ----------------------------------------------------------------------------

struct Designator::Node {
  Kind kind;
  std::vector<Property> properties;
  SourcePos pos;
};

Designator Designator::make(Kind kind, std::vector<Property> properties, SourcePos pos) {
  for (std::size_t i = 0; i < properties.size(); ++i) {
    const Property& p = properties[i];
    if (!is_symbol(p.key)) {
      throw InputError(fmt::format("{}property key '{}' is not a symbol ({})", error_prefix(p.pos),
                                   quote_for_message(p.key), kSymbolRule));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (properties[j].key == p.key) {
        throw InputError(fmt::format("{}duplicate property '{}'", error_prefix(p.pos), p.key));
      }
    }
  }
  const auto type = std::find_if(properties.begin(), properties.end(),
                                 [](const Property& p) { return p.key == "type"; });
  const bool named = std::any_of(properties.begin(), properties.end(),
                                 [](const Property& p) { return p.key == "name"; });
  if (type == properties.end() && kind != Kind::Location && !(kind == Kind::Object && named)) {
    throw InputError(fmt::format("{}{} designator has no (type ...) property{}", error_prefix(pos),
                                 kind_name(kind),
                                 kind == Kind::Object ? " and no (name ...)" : ""));
  }
  if (type != properties.end() && !type->value.is_symbol()) {
    throw InputError(fmt::format("{}type must be a symbol, got {}", error_prefix(type->value.pos()),
                                 type->value.describe()));
  }
  return Designator(std::make_shared<const Node>(Node{kind, std::move(properties), pos}));
}

Kind Designator::kind() const {
  return node_->kind;
}
SourcePos Designator::pos() const {
  return node_->pos;
}
const std::vector<Property>& Designator::properties() const {
  return node_->properties;
}
std::vector<Property>::const_iterator Designator::begin() const {
  return node_->properties.begin();
}
std::vector<Property>::const_iterator Designator::end() const {
  return node_->properties.end();
}
std::size_t Designator::size() const {
  return node_->properties.size();
}

std::string_view Designator::type() const {
  const Value* v = find("type");
  return v ? std::string_view(v->as_symbol()) : std::string_view();
}

const Property* Designator::find_property(std::string_view key) const {
  for (const Property& p : node_->properties) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

const Value* Designator::find(std::string_view key) const {
  const Property* p = find_property(key);
  return p ? &p->value : nullptr;
}

const Value& Designator::at(std::string_view key) const {
  const Value* v = find(key);
  if (!v) {
    throw InputError(fmt::format("{}{} designator{} has no property '{}'", error_prefix(pos()),
                                 kind_name(kind()), type().empty() ? "" : " " + std::string(type()),
                                 key));
  }
  return *v;
}

const Value& Designator::typed(std::string_view key, bool (Value::*is)() const,
                               std::string_view want) const {
  const Value& v = at(key);
  if (!(v.*is)()) {
    throw InputError(
        fmt::format("{}{}: expected {}, got {}", error_prefix(v.pos()), key, want, v.describe()));
  }
  return v;
}

const std::string& Designator::symbol(std::string_view key) const {
  return typed(key, &Value::is_symbol, "a symbol").as_symbol();
}
double Designator::number(std::string_view key) const {
  return typed(key, &Value::is_number, "a number").as_number();
}
const std::string& Designator::string(std::string_view key) const {
  return typed(key, &Value::is_string, "a string").as_string();
}
const Designator& Designator::designator(std::string_view key) const {
  return typed(key, &Value::is_designator, "a designator").as_designator();
}
const ValueList& Designator::list(std::string_view key) const {
  return typed(key, &Value::is_list, "a list").as_list();
}

std::optional<std::string_view> Designator::find_symbol(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return symbol(key);
}
std::optional<double> Designator::find_number(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}
std::optional<std::string_view> Designator::find_string(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return string(key);
}
std::optional<Designator> Designator::find_designator(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return designator(key);
}

Designator Designator::with(std::string_view key, Value value) const {
  std::vector<Property> props = node_->properties;
  auto it =
      std::find_if(props.begin(), props.end(), [&](const Property& p) { return p.key == key; });
  if (it != props.end()) {
    it->value = std::move(value);
  } else {
    props.push_back(Property{std::string(key), std::move(value), {}});
  }
  return make(kind(), std::move(props), pos());
}

Designator Designator::without(std::string_view key) const {
  std::vector<Property> props = node_->properties;
  std::erase_if(props, [&](const Property& p) { return p.key == key; });
  return make(kind(), std::move(props), pos());
}

bool operator==(const Designator& a, const Designator& b) {
  if (a.node_ == b.node_) return true;
  if (a.kind() != b.kind() || a.size() != b.size()) return false;
  return std::all_of(a.begin(), a.end(), [&](const Property& p) {
    const Value* other = b.find(p.key);
    return other && *other == p.value;
  });
}

// --- DesignatorBuilder -------------------------------------------------------------------

DesignatorBuilder& DesignatorBuilder::set(std::string key, Value value) {
  for (const Property& p : properties_) {
    if (p.key == key) throw InputError(fmt::format("designator: duplicate property '{}'", key));
  }
  properties_.push_back(Property{std::move(key), std::move(value), {}});
  return *this;
}

Designator DesignatorBuilder::build() const {
  return Designator::make(kind_, properties_);
}

}  // namespace cutpour
