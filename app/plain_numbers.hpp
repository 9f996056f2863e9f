#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace bijam::app {

// Makes every numeric option of `command` (and of its subcommands) take only what a
// person means by a number: decimal digits (no hex such as 0x40, no empty string
// read as 0), integers within their type's range (never clamped), finite reals (no
// inf or nan). A value that is not is refused with one line naming the option.
void require_plain_numbers(CLI::App& command);

// The same rules for values parsed outside CLI11 (grid files, lists); throw
// InputError naming `what`.
std::int64_t plain_integer(const std::string& text, const std::string& what);
std::uint64_t plain_unsigned(const std::string& text, const std::string& what);
double plain_real(const std::string& text, const std::string& what);

} // namespace bijam::app
