// SPDX-License-Identifier: GPL-3.0-or-later
// The CSV dialect every table of ours shares: optional "# key: value" lines, one header line of
// column names, then rows of numbers separated by commas. Columns are found by name. Errors
// point at FILE:LINE:COL, where COL counts characters in the line (1-based).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gt::io {
class InputFile;
}

namespace gt::io::csv {

// A line longer than this is refused: ours are a few hundred bytes, and a file without line
// ends (or of zeros) would otherwise be read whole into one line.
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

// The lines of a text or of a file, numbered from 1; "\n" and "\r\n" both end a line. A UTF-8
// byte-order mark (spreadsheet exports write one) is skipped. A line returned stays valid until
// the next call.
class LineReader {
public:
  explicit LineReader(std::string_view text);
  // Streams the file: holds one chunk and the line being read, never the whole file. ParseError
  // for a line longer than kMaxLineBytes, saying what the file seems to be instead.
  explicit LineReader(const InputFile& file);
  bool next(std::string_view& line);                     // false at the end of the text
  std::size_t lineNumber() const { return lineNumber_; } // of the line `next` returned last

  // Where the next line starts, to read again from there (a second pass over the rows).
  struct Mark {
    std::uint64_t offset = 0;
    std::size_t lineNumber = 0;
  };
  Mark mark() const { return Mark{bufferStart_ + pos_, lineNumber_}; }
  void rewind(const Mark& mark);

private:
  bool nextInFile(std::string_view& line);

  std::string_view text_; // the text; for a file, the bytes of buffer_
  const InputFile* file_ = nullptr;
  std::string buffer_;
  std::uint64_t bufferStart_ = 0; // file offset of buffer_[0]
  bool atEnd_ = false;
  std::size_t pos_ = 0;
  std::size_t lineNumber_ = 0;
};

struct MetadataEntry {
  std::string key;
  std::string value;
  std::size_t line = 0;
  std::size_t valueColumn = 0;
};

struct Header {
  std::vector<MetadataEntry> metadata; // in file order, keys unique
  std::string_view text;               // the header line
  std::size_t lineNumber = 0;
};

// Reads the "# key: value" lines (a "#" line without a colon is a comment) and blank lines up
// to the header line. ParseError for an empty file, a file without a header, a repeated key, and
// for what is not UTF-8 text with LF or CRLF line ends (UTF-16, CR-only line ends, NUL bytes).
Header readHeader(LineReader& lines, std::string_view fileName);

struct ColumnMap {
  std::vector<std::size_t> fieldOfWanted; // header field (0-based) of each wanted column
  std::vector<std::string> unused;        // names of the header's other columns
  std::size_t fieldCount = 0;
};

// The field of a wanted column the file does not have (an optional one).
inline constexpr std::size_t kNoField = static_cast<std::size_t>(-1);

// Finds each wanted column by name. ParseError naming the column when one is missing or given
// twice. The wanted columns from `requiredCount` on are optional: a file written before they
// existed has none, and their field is kNoField.
ColumnMap mapColumns(const Header& header, std::span<const std::string> wanted, std::string_view fileName,
                     std::size_t requiredCount = static_cast<std::size_t>(-1));

// One warning naming the columns that are read past, or "" when there are none.
std::string unusedColumnsWarning(const ColumnMap& columns);

enum class NumberStatus { Ok, Empty, NotANumber, NaN, Infinite, OutOfRange };
// A decimal number filling `text` (blanks around it and a leading '+' allowed).
NumberStatus parseDecimal(std::string_view text, double& value);
// What is wrong with `text`, for a message that goes on "COLUMN: ".
std::string describeProblem(NumberStatus status, std::string_view text);

enum class EmptyField { Reject, IsNaN };

// A data row split into its fields, with what it takes to say where something is wrong.
struct Row {
  std::string_view fileName;
  std::string_view text;
  std::size_t lineNumber = 0;
  std::vector<std::string_view> fields;

  [[noreturn]] void fail(std::string_view at, const std::string& message) const; // `at` lies in `text`
  // A finite decimal number filling the field (blanks around it allowed).
  double number(std::size_t field, std::string_view columnName, EmptyField empty = EmptyField::Reject) const;
};

// The next data row, which must have exactly `fieldCount` fields; blank lines are skipped. False
// at the end of the text.
bool nextRow(LineReader& lines, std::size_t fieldCount, Row& row);

} // namespace gt::io::csv
