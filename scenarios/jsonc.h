#pragma once
// JSON with comments, as the dVRK's configuration files are written (jsoncpp reads `//` and `/* */`
// comments; ../shared/facts.md, "Loading results into a dVRK"), parsed into a tree that keeps where
// every value lies in the text, so that a tool can replace a few values and leave every other byte
// of the lab's file (its comments, its layout) as it was: a text patch, never a re-serialisation.
//
// The reader is lenient where jsoncpp is (comments anywhere between tokens, a trailing comma before
// `]` or `}`) and strict elsewhere (it refuses what jsoncpp refuses: unquoted keys, single quotes,
// unterminated strings or comments).

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rigidcal::scenarios::jsonc {

struct Value;

/// One member of an object: its key and where the key's text starts.
struct Member {
  std::string key;
  std::size_t key_begin = 0;  ///< Offset of the key's opening quote.
  std::vector<Value> value;   ///< Exactly one element (a vector, because Value is incomplete here).
  const Value& get() const { return value.front(); }
};

enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

/// A parsed value and its span [begin, end) in the text (end is one past its last character).
struct Value {
  Kind kind = Kind::kNull;
  std::size_t begin = 0, end = 0;
  int line = 0;      ///< 1-based line of `begin`, for messages.
  std::string text;  ///< A string's decoded contents, a number's or a literal's source text.
  bool boolean = false;
  std::vector<Value> items;     ///< Array elements.
  std::vector<Member> members;  ///< Object members, in file order (duplicates kept).

  /// The first member called `key` of an object, or nullptr (also when this is not an object).
  const Value* Find(const std::string& key) const;
  /// Every member called `key` (an object may repeat a key; jsoncpp keeps the last).
  std::vector<const Member*> FindAll(const std::string& key) const;
  bool IsString() const { return kind == Kind::kString; }
};

/// A syntax error: what() reads "FILE:LINE: message".
class ParseError : public std::runtime_error {
 public:
  ParseError(const std::filesystem::path& file, int line, const std::string& message);
  int line() const { return line_; }

 private:
  int line_;
};

/// Parses `text` (from `file`, named in messages). Throws ParseError.
Value Parse(const std::string& text, const std::filesystem::path& file);

/// The 1-based line of offset `offset` in `text`.
int LineOf(const std::string& text, std::size_t offset);

/// The indentation (spaces and tabs) of the line that holds `offset`.
std::string IndentOf(const std::string& text, std::size_t offset);

/// A replacement of the span [begin, end) of a text by `replacement` (begin == end inserts).
struct Edit {
  std::size_t begin = 0, end = 0;
  std::string replacement;
};

/// `text` with every edit applied. Edits must not overlap (std::invalid_argument otherwise); their
/// order does not matter.
std::string ApplyEdits(const std::string& text, std::vector<Edit> edits);

/// `value` as a JSON string literal (quotes, escapes).
std::string Quote(const std::string& value);

}  // namespace rigidcal::scenarios::jsonc
