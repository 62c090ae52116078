#pragma once
/// \file printable_text.h
/// Text that prints as one line on any terminal: what error messages become, since they may
/// quote a file's own bytes (a mutated PLY's property type, a name in a binary header).

#include <string>
#include <string_view>

namespace skinpose {

/// `text` with every control byte (newlines and tabs included), DEL and every byte that is
/// not part of well-formed UTF-8 written as `\xNN`; well-formed UTF-8 (°, …) is kept.
std::string printable_line(std::string_view text);

/// Whether `text` is one line of printable, well-formed UTF-8 (printable_line leaves it as it is).
bool is_printable_line(std::string_view text);

}  // namespace skinpose
