#pragma once
// Every HD error code with its name and what it means for the user: the
// plugin's messages come from here (docs/phantom.md lists the same table).
#include <span>
#include <string>

#include "hd_api.hpp"

namespace haptic::plugins::phantom {

struct HdErrorEntry {
  hd::HDerror code;
  const char* name;     // "HD_COMM_ERROR"
  const char* meaning;  // what happened and what to do
};

std::span<const HdErrorEntry> hd_error_table();

// The entry of `code`, or null for a code not in the table.
const HdErrorEntry* find_hd_error(hd::HDerror code) noexcept;

// "HD_COMM_ERROR (0x302, internal 5): <meaning>"; `vendor_text` (the HD's own
// hdGetErrorString) is appended when given.
std::string describe_hd_error(hd::HDerror code, int internal_code, const char* vendor_text);

}  // namespace haptic::plugins::phantom
