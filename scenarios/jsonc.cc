#include "scenarios/jsonc.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace rigidcal::scenarios::jsonc {
namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::filesystem::path& file) : text_(text), file_(file) {}

  Value ParseDocument() {
    SkipSpaceAndComments();
    Value root = ParseValue();
    SkipSpaceAndComments();
    if (pos_ != text_.size()) Fail(pos_, "unexpected text after the top-level value");
    return root;
  }

 private:
  // Deeper nesting is refused rather than recursed into (each level is a C++ stack frame; a file
  // of 10,000 '[' overflowed the stack, found by fuzz_dvrk_json). The dVRK's configurations nest
  // fewer than 10 levels.
  static constexpr int kMaxDepth = 100;

  [[noreturn]] void Fail(std::size_t at, const std::string& message) {
    throw ParseError(file_, Line(std::min(at, text_.size())), message);
  }

  // The line of `offset`, counted on from the last one asked for (values are parsed in order, so
  // the whole file is counted about once; LineOf from the start for each value was quadratic).
  int Line(std::size_t offset) {
    if (offset < line_offset_) {
      line_offset_ = 0;
      line_ = 1;
    }
    line_ +=
        static_cast<int>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(line_offset_),
                                    text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    line_offset_ = offset;
    return line_;
  }

  // One more level of arrays and objects for the lifetime of the guard.
  class DepthGuard {
   public:
    explicit DepthGuard(Parser& parser) : parser_(parser) {
      if (++parser_.depth_ > kMaxDepth) {
        parser_.Fail(parser_.pos_,
                     "arrays and objects nested more than " + std::to_string(kMaxDepth) + " deep");
      }
    }
    ~DepthGuard() { --parser_.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;

   private:
    Parser& parser_;
  };

  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return AtEnd() ? '\0' : text_[pos_]; }

  void SkipSpaceAndComments() {
    while (!AtEnd()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (!AtEnd() && text_[pos_] != '\n') ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        const std::size_t start = pos_;
        const std::size_t close = text_.find("*/", pos_ + 2);
        if (close == std::string::npos) Fail(start, "unterminated /* comment");
        pos_ = close + 2;
      } else {
        return;
      }
    }
  }

  Value ParseValue() {
    if (AtEnd()) Fail(pos_, "unexpected end of the file, expected a value");
    const char c = Peek();
    if (c == '{') return ParseObject();
    if (c == '[') return ParseArray();
    if (c == '"') return ParseString();
    if (c == '-' || (c >= '0' && c <= '9')) return ParseNumber();
    for (const char* literal : {"true", "false", "null"}) {
      const std::string word(literal);
      if (text_.compare(pos_, word.size(), word) == 0) {
        Value v;
        v.kind = word == "null" ? Kind::kNull : Kind::kBool;
        v.boolean = word == "true";
        v.begin = pos_;
        v.line = Line(pos_);
        v.text = word;
        pos_ += word.size();
        v.end = pos_;
        return v;
      }
    }
    Fail(pos_, std::string("unexpected character '") + c + "', expected a value");
  }

  Value ParseObject() {
    const DepthGuard level(*this);
    Value v;
    v.kind = Kind::kObject;
    v.begin = pos_;
    v.line = Line(pos_);
    ++pos_;  // {
    SkipSpaceAndComments();
    while (true) {
      if (Peek() == '}') break;
      if (Peek() != '"')
        Fail(pos_,
             "expected a quoted key or '}' in the object opened on line " + std::to_string(v.line));
      Member member;
      member.key_begin = pos_;
      member.key = ParseString().text;
      SkipSpaceAndComments();
      if (Peek() != ':') Fail(pos_, "expected ':' after the key \"" + member.key + "\"");
      ++pos_;
      SkipSpaceAndComments();
      member.value.push_back(ParseValue());
      v.members.push_back(std::move(member));
      SkipSpaceAndComments();
      if (Peek() == ',') {
        ++pos_;
        SkipSpaceAndComments();
        continue;  // a trailing comma before '}' is accepted, as jsoncpp does
      }
      if (Peek() != '}')
        Fail(pos_, "expected ',' or '}' in the object opened on line " + std::to_string(v.line));
    }
    ++pos_;  // }
    v.end = pos_;
    return v;
  }

  Value ParseArray() {
    const DepthGuard level(*this);
    Value v;
    v.kind = Kind::kArray;
    v.begin = pos_;
    v.line = Line(pos_);
    ++pos_;  // [
    SkipSpaceAndComments();
    while (true) {
      if (Peek() == ']') break;
      v.items.push_back(ParseValue());
      SkipSpaceAndComments();
      if (Peek() == ',') {
        ++pos_;
        SkipSpaceAndComments();
        continue;
      }
      if (Peek() != ']')
        Fail(pos_, "expected ',' or ']' in the array opened on line " + std::to_string(v.line));
    }
    ++pos_;  // ]
    v.end = pos_;
    return v;
  }

  Value ParseString() {
    Value v;
    v.kind = Kind::kString;
    v.begin = pos_;
    v.line = Line(pos_);
    ++pos_;  // "
    while (true) {
      if (AtEnd() || text_[pos_] == '\n') Fail(v.begin, "unterminated string");
      const char c = text_[pos_++];
      if (c == '"') break;
      if (c != '\\') {
        v.text.push_back(c);
        continue;
      }
      if (AtEnd()) Fail(v.begin, "unterminated string");
      const char e = text_[pos_++];
      switch (e) {
        case '"':
          v.text.push_back('"');
          break;
        case '\\':
          v.text.push_back('\\');
          break;
        case '/':
          v.text.push_back('/');
          break;
        case 'b':
          v.text.push_back('\b');
          break;
        case 'f':
          v.text.push_back('\f');
          break;
        case 'n':
          v.text.push_back('\n');
          break;
        case 'r':
          v.text.push_back('\r');
          break;
        case 't':
          v.text.push_back('\t');
          break;
        case 'u': {
          if (pos_ + 4 > text_.size() ||
              !std::all_of(text_.begin() + static_cast<std::ptrdiff_t>(pos_),
                           text_.begin() + static_cast<std::ptrdiff_t>(pos_ + 4), [](char h) {
                             return std::isxdigit(static_cast<unsigned char>(h)) != 0;
                           })) {
            Fail(pos_, "a \\u escape needs 4 hex digits");
          }
          const unsigned code =
              static_cast<unsigned>(std::stoul(text_.substr(pos_, 4), nullptr, 16));
          pos_ += 4;
          // Configuration names are ASCII; anything else is kept as UTF-8 of the code unit.
          if (code < 0x80) {
            v.text.push_back(static_cast<char>(code));
          } else if (code < 0x800) {
            v.text.push_back(static_cast<char>(0xC0 | (code >> 6)));
            v.text.push_back(static_cast<char>(0x80 | (code & 0x3F)));
          } else {
            v.text.push_back(static_cast<char>(0xE0 | (code >> 12)));
            v.text.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
            v.text.push_back(static_cast<char>(0x80 | (code & 0x3F)));
          }
          break;
        }
        default:
          Fail(pos_ - 1, std::string("unknown escape '\\") + e + "' in a string");
      }
    }
    v.end = pos_;
    return v;
  }

  Value ParseNumber() {
    Value v;
    v.kind = Kind::kNumber;
    v.begin = pos_;
    v.line = Line(pos_);
    if (Peek() == '-') ++pos_;
    const std::size_t digits = pos_;
    while (!AtEnd() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (pos_ == digits) Fail(v.begin, "a number needs digits");
    if (Peek() == '.') {
      ++pos_;
      const std::size_t fraction = pos_;
      while (!AtEnd() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      if (pos_ == fraction) Fail(v.begin, "a number needs digits after '.'");
    }
    if (Peek() == 'e' || Peek() == 'E') {
      ++pos_;
      if (Peek() == '+' || Peek() == '-') ++pos_;
      const std::size_t exponent = pos_;
      while (!AtEnd() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      if (pos_ == exponent) Fail(v.begin, "a number needs digits in its exponent");
    }
    v.end = pos_;
    v.text = text_.substr(v.begin, v.end - v.begin);
    return v;
  }

  const std::string& text_;
  const std::filesystem::path& file_;
  std::size_t pos_ = 0;
  int depth_ = 0;                // arrays and objects open at pos_
  std::size_t line_offset_ = 0;  // Line(): the offset last asked for and its line
  int line_ = 1;
};

}  // namespace

ParseError::ParseError(const std::filesystem::path& file, int line, const std::string& message)
    : std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + message),
      line_(line) {}

const Value* Value::Find(const std::string& key) const {
  for (const Member& member : members) {
    if (member.key == key) return &member.get();
  }
  return nullptr;
}

std::vector<const Member*> Value::FindAll(const std::string& key) const {
  std::vector<const Member*> found;
  for (const Member& member : members) {
    if (member.key == key) found.push_back(&member);
  }
  return found;
}

Value Parse(const std::string& text, const std::filesystem::path& file) {
  return Parser(text, file).ParseDocument();
}

int LineOf(const std::string& text, std::size_t offset) {
  const std::size_t end = std::min(offset, text.size());
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
}

std::string IndentOf(const std::string& text, std::size_t offset) {
  const std::size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1);
  std::size_t i = line_start == std::string::npos ? 0 : (offset == 0 ? 0 : line_start + 1);
  std::string indent;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) indent.push_back(text[i++]);
  return indent;
}

std::string ApplyEdits(const std::string& text, std::vector<Edit> edits) {
  std::sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  std::string out;
  std::size_t at = 0;
  for (const Edit& edit : edits) {
    if (edit.begin < at || edit.end < edit.begin || edit.end > text.size()) {
      throw std::invalid_argument("jsonc::ApplyEdits: overlapping or out-of-range edit at offset " +
                                  std::to_string(edit.begin));
    }
    out.append(text, at, edit.begin - at);
    out += edit.replacement;
    at = edit.end;
  }
  out.append(text, at, std::string::npos);
  return out;
}

std::string Quote(const std::string& value) {
  std::string out = "\"";
  for (const char c : value) {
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
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
          out += escaped;
        } else {
          out.push_back(c);
        }
    }
  }
  return out + "\"";
}

}  // namespace rigidcal::scenarios::jsonc
