#pragma once
// "Did you mean" for a misspelt name, public so that plugins (operator and
// segment types) and clients (stabilizer labels, command-line choices) give
// the same hint as the core's key tables.
#include <string>
#include <string_view>
#include <vector>

#include <boost/config.hpp>

namespace haptic {

// "; did you mean \"x\"?" for the closest of `known` within two edits (one
// below four letters; case and '-'/'_' differences count as none), else "".
BOOST_SYMBOL_VISIBLE std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

}  // namespace haptic
