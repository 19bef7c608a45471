// What the fuzz entry points assert. A failed check aborts, which libFuzzer reports as a crash
// (with the input saved) and the corpus replay reports as a failed test.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace mppi::fuzz {

inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

// A parser's error: one line "<name>:<line>: <reason>", the line within the input (line 0 only
// for the whole file), and short: the message quotes the input only in part.
inline void require_parse_error(std::string_view message, std::string_view name, std::string_view input) {
  require(message.find('\n') == std::string_view::npos, "error message spans lines");
  require(message.size() < 600, "error message longer than 600 characters");
  require(message.substr(0, name.size()) == name && message.size() > name.size() && message[name.size()] == ':',
          "error message does not start with '<name>:'");
  const std::string_view rest = message.substr(name.size() + 1);
  const std::size_t digits = std::min(rest.find_first_not_of("0123456789"), rest.size());
  require(digits > 0 && digits < 10 && rest.substr(digits, 2) == ": ", "error message has no '<line>: '");
  const long line = std::stol(std::string(rest.substr(0, digits)));
  const long lines = 1 + static_cast<long>(std::count(input.begin(), input.end(), '\n'));
  require(line <= lines, "error names a line past the end of the input");
}

}  // namespace mppi::fuzz
