// Small text helpers every part of the project uses: one definition each.
#pragma once

#include <string>
#include <string_view>

namespace mppi {

// `s` without leading and trailing spaces, tabs and carriage returns.
std::string_view trim(std::string_view s);

// `s` with & < > " ' replaced by their XML entities (attribute values and text alike) and the
// control characters XML 1.0 forbids dropped.
std::string xml_escape(std::string_view s);

}  // namespace mppi
