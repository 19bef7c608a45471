// Fuzz entry point of the transaction-file parser (vectors/FORMAT.md): any input either fails
// with a one-line "<name>:<line>:" error, or parses, and then writes back to text that parses to
// the same text again (the format's byte-exact round trip).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "tests/fuzz/fuzz_check.hpp"
#include "vectors/transaction_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  constexpr std::string_view kName = "fuzz.txt";
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  mppi::vectors::TransactionFile file;
  try {
    file = mppi::vectors::parse_transactions(input, std::string(kName));
  } catch (const std::runtime_error& e) {  // the documented error; anything else escapes and crashes
    mppi::fuzz::require_parse_error(e.what(), kName, input);
    return 0;
  }
  const int N = file.params.N;
  for (const auto& t : file.transactions)
    mppi::fuzz::require(t.in.u.rows() == N && t.in.xref.rows() == N && t.out.u_next.rows() == N,
                        "a transaction's rows differ from N");
  const std::string once = mppi::vectors::format_transactions(file);
  const std::string twice = mppi::vectors::format_transactions(mppi::vectors::parse_transactions(once, "again.txt"));
  mppi::fuzz::require(once == twice, "format(parse(format(x))) differs from format(x)");
  return 0;
}
