#pragma once
/// \file notice.h
/// One-line notes for the user about input that was read but mended on the way (animation
/// keys past the animation's end, clamped): "skinpose: note: FILE: what" on stderr, or to a
/// sink set by whoever embeds the library (tests, a server).

#include <functional>
#include <string_view>

namespace skinpose {

using NoticeSink = std::function<void(std::string_view)>;

/// Where notices go from now on; an empty sink restores stderr.
void set_notice_sink(NoticeSink sink);

void notice(std::string_view message);

}  // namespace skinpose
