// CSV: the one writer of every CSV report of the project. RFC 4180: comma-separated, CRLF-free
// (LF line ends, which RFC 4180 readers accept), a field quoted when it holds a comma, a quote,
// a CR or an LF, with quotes doubled inside. The first column of every file is format_version,
// so a reader can tell which layout it has.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mppi::uvm {

// One field as RFC 4180 writes it.
std::string csv_field(std::string_view s);

class CsvWriter {
 public:
  // columns: the header after format_version; every row must have as many.
  CsvWriter(int format_version, std::vector<std::string> columns);
  void row(const std::vector<std::string>& cells);
  const std::string& text() const { return text_; }

 private:
  std::string version_;
  std::size_t columns_;
  std::string text_;
};

// Parses RFC 4180 text back into rows of fields (tests, tools); throws on an unterminated quote.
std::vector<std::vector<std::string>> parse_csv(std::string_view text);

}  // namespace mppi::uvm
