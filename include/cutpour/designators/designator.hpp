#pragma once
/// The designator data model (docs/designators.md): an immutable tree of underdetermined
/// descriptions such as (an action (type cutting) (object (an object (type bread)))).
/// A Designator is a cheap-to-copy handle on a shared immutable node.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cutpour {

/// What a designator describes.
enum class Kind { Object, Action, Location, Motion };

/// "object", "action", "location" or "motion".
std::string_view kind_name(Kind kind);
/// The kind named `name`, or nullopt.
std::optional<Kind> kind_from_name(std::string_view name);
/// The canonical article: "an" for object and action, "a" for location and motion.
std::string_view article(Kind kind);

/// Where a value came from in S-expression text (1-based, columns in bytes); line 0 means
/// unknown (JSON or the builder), in which case errors name a JSON path instead.
struct SourcePos {
  int line = 0;
  int column = 0;
};

/// "designator:LINE:COL: " for a known position, otherwise "designator: ".
std::string error_prefix(SourcePos pos);

/// A bare word such as `left` or `cutting`: lowercase, see is_symbol().
struct Symbol {
  std::string name;
  friend bool operator==(const Symbol&, const Symbol&) = default;
};

class Value;
struct Property;
using ValueList = std::vector<Value>;

/// An immutable description: a kind and an ordered list of properties with unique keys.
/// Every object, action and motion designator has a symbol-valued `type`; a location may
/// omit it. Equality ignores property order and source positions.
class Designator {
 public:
  /// @throws InputError (positioned by `pos` and the properties' positions) on an invalid or
  /// duplicate key, or a missing or non-symbol `type` where one is needed.
  static Designator make(Kind kind, std::vector<Property> properties, SourcePos pos = {});

  Kind kind() const;
  /// The `type` symbol; empty only for a location designator without one.
  std::string_view type() const;
  /// Position of the opening parenthesis in S-expression text, if parsed from one.
  SourcePos pos() const;

  const std::vector<Property>& properties() const;
  std::vector<Property>::const_iterator begin() const;
  std::vector<Property>::const_iterator end() const;
  std::size_t size() const;

  bool has(std::string_view key) const { return find(key) != nullptr; }
  /// The value of `key`, or nullptr.
  const Value* find(std::string_view key) const;
  /// The property of `key`, or nullptr.
  const Property* find_property(std::string_view key) const;

  /// Typed accessors. @throws InputError naming the key if it is missing or of another type.
  const Value& at(std::string_view key) const;
  const std::string& symbol(std::string_view key) const;
  double number(std::string_view key) const;
  const std::string& string(std::string_view key) const;
  const Designator& designator(std::string_view key) const;
  const ValueList& list(std::string_view key) const;

  /// Optional variants: nullopt if missing. @throws InputError if present with another type.
  std::optional<std::string_view> find_symbol(std::string_view key) const;
  std::optional<double> find_number(std::string_view key) const;
  std::optional<std::string_view> find_string(std::string_view key) const;
  std::optional<Designator> find_designator(std::string_view key) const;

  /// A copy with `key` set to `value` (replaced in place, or appended).
  /// @throws InputError as make() does.
  Designator with(std::string_view key, Value value) const;
  /// A copy without `key`. @throws InputError when removing a required `type`.
  Designator without(std::string_view key) const;

  friend bool operator==(const Designator& a, const Designator& b);

 private:
  struct Node;
  explicit Designator(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  const Value& typed(std::string_view key, bool (Value::*is)() const, std::string_view want) const;

  std::shared_ptr<const Node> node_;
};

/// A property value: symbol, number, string, nested designator or list of values.
/// Equality ignores source positions; numbers compare exactly.
class Value {
 public:
  /// @throws InputError if the symbol is not lowercase-word shaped or is `a`/`an`.
  Value(Symbol symbol, SourcePos pos = {});
  Value(double number, SourcePos pos = {});
  Value(int number, SourcePos pos = {}) : Value(static_cast<double>(number), pos) {}
  Value(Designator designator, SourcePos pos = {});
  Value(ValueList list, SourcePos pos = {});
  /// A quoted string. @throws InputError on invalid UTF-8 or control characters other
  /// than newline and tab.
  static Value string(std::string text, SourcePos pos = {});
  /// Shorthand for Value(Symbol{name}).
  static Value symbol(std::string name, SourcePos pos = {});

  bool is_symbol() const { return std::holds_alternative<Symbol>(v_); }
  bool is_number() const { return std::holds_alternative<double>(v_); }
  bool is_string() const { return std::holds_alternative<String>(v_); }
  bool is_designator() const { return std::holds_alternative<Designator>(v_); }
  bool is_list() const { return std::holds_alternative<ValueList>(v_); }

  /// The payloads; each asserts the matching is_*() (a programmer bug otherwise).
  const std::string& as_symbol() const;
  double as_number() const;
  const std::string& as_string() const;
  const Designator& as_designator() const;
  const ValueList& as_list() const;

  SourcePos pos() const { return pos_; }
  /// Short description for messages, e.g. "the number 3", "an object designator".
  std::string describe() const;

  friend bool operator==(const Value& a, const Value& b) { return a.v_ == b.v_; }

 private:
  struct String {
    std::string text;
    friend bool operator==(const String&, const String&) = default;
  };
  Value(String s, SourcePos pos) : v_(std::move(s)), pos_(pos) {}

  std::variant<Symbol, double, String, Designator, ValueList> v_;
  SourcePos pos_;
};

/// One (key value) pair of a designator; `pos` is where the property starts.
struct Property {
  std::string key;
  Value value;
  SourcePos pos;
};

/// Builds a designator step by step:
///   DesignatorBuilder(Kind::Action).type("cutting").set("object", bread)
///       .set("slice-thickness", 0.02).build()
/// A plain C string given to set() is a symbol; use Value::string() for quoted text.
class DesignatorBuilder {
 public:
  explicit DesignatorBuilder(Kind kind) : kind_(kind) {}

  DesignatorBuilder& type(std::string type) { return set("type", Symbol{std::move(type)}); }
  /// @throws InputError on a duplicate key.
  DesignatorBuilder& set(std::string key, Value value);
  DesignatorBuilder& set(std::string key, const char* symbol) {
    return set(std::move(key), Symbol{symbol});
  }
  /// @throws InputError as Designator::make() does.
  Designator build() const;

 private:
  Kind kind_;
  std::vector<Property> properties_;
};

/// A symbol: [a-z][a-z0-9_.-]*, and neither `a` nor `an` (the articles). Keys follow the
/// same rule.
bool is_symbol(std::string_view text);

}  // namespace cutpour
