#pragma once
// "Did you mean" for a name that is not among the known ones: for plugins
// and clients that check names of their own (segment types, labels, claim
// definitions), with the same rule as every key of a scene.
#include <string>
#include <string_view>
#include <vector>

#include <boost/config.hpp>

namespace haptic {

// "; did you mean \"x\"?" for the closest of `known` within two edits (case
// and '-'/'_' differences count as none; one edit for names under 4
// letters), else "".
BOOST_SYMBOL_VISIBLE std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

}  // namespace haptic
