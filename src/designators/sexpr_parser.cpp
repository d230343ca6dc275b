#include <cctype>
#include <charconv>

#include <fmt/format.h>

#include "cutpour/designators/sexpr.hpp"
#include "cutpour/designators/text.hpp"
#include "cutpour/errors.hpp"

namespace cutpour {

namespace {

struct Token {
  enum Kind { LParen, RParen, String, Atom, End };
  Kind kind = End;
  std::string text;  // the atom, or the string's decoded contents
  SourcePos pos;
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool ends_atom(char c) {
  return is_space(c) || c == '(' || c == ')' || c == '"' || c == ';';
}

bool looks_like_number(std::string_view a) {
  const auto digit = [&](std::size_t i) {
    return i < a.size() && std::isdigit(static_cast<unsigned char>(a[i]));
  };
  std::size_t i = (a[0] == '+' || a[0] == '-') ? 1 : 0;
  return digit(i) || (i < a.size() && a[i] == '.' && digit(i + 1));
}

[[noreturn]] void fail(SourcePos pos, const std::string& message) {
  throw InputError(error_prefix(pos) + message);
}

std::string shown(const Token& t) {
  switch (t.kind) {
    case Token::LParen:
      return "'('";
    case Token::RParen:
      return "')'";
    case Token::String:
      return fmt::format("the string \"{}\"", quote_for_message(t.text));
    case Token::Atom:
      return fmt::format("'{}'", quote_for_message(t.text));
    case Token::End:
      break;
  }
  return "the end of the input";
}

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  const Token& peek() {
    if (!peeked_) {
      token_ = lex();
      peeked_ = true;
    }
    return token_;
  }
  Token next() {
    peek();
    peeked_ = false;
    return std::move(token_);
  }

 private:
  char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }
  bool done() const { return i_ >= text_.size(); }
  char advance() {
    const char c = text_[i_++];
    if (c == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else {
      ++pos_.column;
    }
    return c;
  }

  void skip_space_and_comments() {
    while (!done()) {
      if (is_space(at(i_))) {
        advance();
      } else if (at(i_) == ';') {
        while (!done() && at(i_) != '\n') advance();
      } else {
        return;
      }
    }
  }

  Token lex() {
    skip_space_and_comments();
    Token t;
    t.pos = pos_;
    if (done()) return t;
    const char c = at(i_);
    if (c == '(' || c == ')') {
      advance();
      t.kind = c == '(' ? Token::LParen : Token::RParen;
      return t;
    }
    if (c == '"') return lex_string(t);
    t.kind = Token::Atom;
    const std::size_t start = i_;
    while (!done() && !ends_atom(at(i_))) advance();
    t.text = std::string(text_.substr(start, i_ - start));
    return t;
  }

  Token lex_string(Token t) {
    t.kind = Token::String;
    advance();
    while (true) {
      if (done()) fail(t.pos, "unterminated string");
      const SourcePos here = pos_;
      const char c = advance();
      if (c == '"') break;
      if (c != '\\') {
        t.text += c;
        continue;
      }
      const char e = done() ? '\0' : advance();
      switch (e) {
        case '"':
        case '\\':
          t.text += e;
          break;
        case 'n':
          t.text += '\n';
          break;
        case 't':
          t.text += '\t';
          break;
        default:
          fail(here, fmt::format("unknown escape '\\{}' in string (use \\\" \\\\ \\n or \\t)",
                                 quote_for_message(std::string(1, e))));
      }
    }
    if (auto problem = text_problem(t.text)) fail(t.pos, "string " + *problem);
    return t;
  }

  std::string_view text_;
  std::size_t i_ = 0;
  SourcePos pos_{1, 1};
  Token token_;
  bool peeked_ = false;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : lex_(text) {}

  Designator document() {
    const Token first = lex_.next();
    if (first.kind == Token::End) fail(first.pos, "empty input: expected a designator");
    if (first.kind != Token::LParen) {
      fail(first.pos, fmt::format("expected '(' to start a designator, got {}", shown(first)));
    }
    Designator d = designator(first.pos, 1);
    const Token& rest = lex_.peek();
    if (rest.kind != Token::End) {
      fail(rest.pos, fmt::format("unexpected {} after the end of the designator", shown(rest)));
    }
    return d;
  }

 private:
  static void check_depth(SourcePos pos, int depth) {
    if (depth > kMaxDesignatorDepth) {
      fail(pos, fmt::format("nesting deeper than {} designators and lists", kMaxDesignatorDepth));
    }
  }

  [[noreturn]] static void unclosed(const Token& end, std::string_view what, SourcePos open) {
    fail(end.pos,
         fmt::format("unexpected end of input: missing ')' to close the {} opened at {}:{}", what,
                     open.line, open.column));
  }

  // After the '(' at `open`.
  Designator designator(SourcePos open, int depth) {
    check_depth(open, depth);
    const Token art = lex_.next();
    if (art.kind != Token::Atom || (art.text != "a" && art.text != "an")) {
      if (art.kind == Token::End) unclosed(art, "designator", open);
      fail(art.pos, fmt::format("expected the article 'a' or 'an', got {}", shown(art)));
    }
    const Token kind_token = lex_.next();
    const auto kind =
        kind_token.kind == Token::Atom ? kind_from_name(kind_token.text) : std::nullopt;
    if (!kind) {
      if (kind_token.kind == Token::End) unclosed(kind_token, "designator", open);
      fail(kind_token.pos, fmt::format("expected a kind (object, action, location or motion), "
                                       "got {}",
                                       shown(kind_token)));
    }
    std::vector<Property> props;
    while (true) {
      const Token t = lex_.next();
      if (t.kind == Token::RParen) break;
      if (t.kind == Token::End) unclosed(t, "designator", open);
      if (t.kind != Token::LParen) {
        fail(t.pos, fmt::format("expected '(' to start a property or ')' to end the designator, "
                                "got {}",
                                shown(t)));
      }
      props.push_back(property(t.pos, depth, props));
    }
    return Designator::make(*kind, std::move(props), open);
  }

  // After the '(' at `open`.
  Property property(SourcePos open, int depth, const std::vector<Property>& earlier) {
    const Token key = lex_.next();
    if (key.kind == Token::End) unclosed(key, "property", open);
    if (key.kind != Token::Atom || !is_symbol(key.text)) {
      fail(key.pos, fmt::format("expected a property key ({}), got {}", kSymbolRule, shown(key)));
    }
    for (const Property& p : earlier) {
      if (p.key == key.text) {
        fail(key.pos, fmt::format("duplicate property '{}' (first given at {}:{})", key.text,
                                  p.pos.line, p.pos.column));
      }
    }
    if (lex_.peek().kind == Token::RParen) {
      fail(lex_.peek().pos, fmt::format("property '{}' has no value", key.text));
    }
    Value v = value(depth);
    const Token close = lex_.next();
    if (close.kind == Token::End) unclosed(close, "property", open);
    if (close.kind != Token::RParen) {
      fail(close.pos, fmt::format("property '{}' has more than one value; write several values "
                                  "as a list, e.g. ({} (1 2 3))",
                                  key.text, key.text));
    }
    return Property{key.text, std::move(v), open};
  }

  Value value(int depth) {
    const Token t = lex_.next();
    switch (t.kind) {
      case Token::Atom:
        return atom(t);
      case Token::String:
        return Value::string(t.text, t.pos);
      case Token::LParen: {
        const Token& head = lex_.peek();
        if (head.kind == Token::Atom && (head.text == "a" || head.text == "an")) {
          return Value(designator(t.pos, depth + 1), t.pos);
        }
        return list(t.pos, depth + 1);
      }
      case Token::RParen:
        fail(t.pos, "expected a value, got ')'");
      case Token::End:
        break;
    }
    fail(t.pos, "unexpected end of input: expected a value");
  }

  // After the '(' at `open`.
  Value list(SourcePos open, int depth) {
    check_depth(open, depth);
    ValueList items;
    while (lex_.peek().kind != Token::RParen) {
      if (lex_.peek().kind == Token::End) unclosed(lex_.peek(), "list", open);
      items.push_back(value(depth));
    }
    lex_.next();
    return Value(std::move(items), open);
  }

  static Value atom(const Token& t) {
    const std::string& a = t.text;
    if (looks_like_number(a)) return Value(number(t), t.pos);
    if (is_symbol(a)) return Value(Symbol{a}, t.pos);
    if (a == "a" || a == "an") {
      fail(t.pos,
           fmt::format("the article '{}' can only start a designator: ({} object ...)", a, a));
    }
    for (char c : a) {
      if (std::isupper(static_cast<unsigned char>(c))) {
        fail(t.pos, fmt::format("symbols are lowercase: '{}'", quote_for_message(a)));
      }
    }
    fail(t.pos,
         fmt::format("unexpected token '{}' (a symbol is {})", quote_for_message(a), kSymbolRule));
  }

  static double number(const Token& t) {
    std::string_view a = t.text;
    if (a[0] == '+') a.remove_prefix(1);
    double x = 0;
    const auto [end, ec] = std::from_chars(a.data(), a.data() + a.size(), x);
    if (ec == std::errc::result_out_of_range) {
      fail(t.pos, fmt::format("number '{}' is out of range", quote_for_message(t.text)));
    }
    if (ec != std::errc() || end != a.data() + a.size()) {
      fail(t.pos, fmt::format("bad number '{}'", quote_for_message(t.text)));
    }
    return x;
  }

  Lexer lex_;
};

}  // namespace

Designator parse_sexpr(std::string_view text) {
  if (text.size() > kMaxDesignatorBytes) {
    throw InputError(fmt::format("designator: input is {} bytes; the limit is {}", text.size(),
                                 kMaxDesignatorBytes));
  }
  return Parser(text).document();
}

}  // namespace cutpour
