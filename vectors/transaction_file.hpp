// Recorded control-step transactions: the versioned text format of vectors/FORMAT.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "golden/controller.hpp"
#include "golden/params.hpp"

namespace mppi::vectors {

// The version written; the reader also takes version 1 (FORMAT.md).
inline constexpr int kFormatVersion = 2;

struct TransactionFile {
  std::string profile;     // profile the parameters started from (informational)
  Params params;           // the parameters every transaction was computed with
  std::string track;       // track name, e.g. "track1"
  int start = 0;           // start point index on that track
  std::vector<Transaction> transactions;
};

// Throws std::runtime_error "<path>:<line>: <reason>" on any malformed input.
TransactionFile load_transactions(const std::string& path);
// The same parser on text in memory (fuzzing, tests); `path` only names the source in errors.
TransactionFile parse_transactions(std::string_view text, const std::string& path);

// Writes atomically (a temporary beside the file, then rename).
void save_transactions(const TransactionFile& file, const std::string& path);
// The text save_transactions writes: parse_transactions of it gives `file` back exactly.
std::string format_transactions(const TransactionFile& file);

// The *.txt transaction files of a directory, sorted by name; throws if there are none.
std::vector<std::string> list_transaction_files(const std::string& dir);

// Throws std::runtime_error naming `path` and the first parameter that differs from `expected`.
void require_params(const TransactionFile& file, const Params& expected, const std::string& path);

}  // namespace mppi::vectors
