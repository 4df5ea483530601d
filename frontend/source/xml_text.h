// Text written inside XML (SVG, JUnit, the viewer's HTML page): what every
// writer of such a file escapes its text with, so that any name, gloss or
// message gives a well-formed document.
#pragma once

#include <string>
#include <string_view>

namespace zebc {

// `s` as XML character data or an attribute value: `& < > " '` as entities,
// a carriage return as `&#13;`; what XML 1.0 cannot carry (control
// characters other than tab and newline, U+FFFE, U+FFFF, invalid UTF-8)
// as U+FFFD.
std::string xml_escape(std::string_view s);

}  // namespace zebc
