// xml_escape: the one escaping of text that every XML writer (SVG, JUnit,
// the viewer's page) uses.
#include <gtest/gtest.h>

#include "frontend/source/xml_text.h"

using zebc::xml_escape;

TEST(XmlText, MarkupCharactersBecomeEntities) {
  EXPECT_EQ(xml_escape("a < 0.5 & b > \"c\" 'd'"), "a &lt; 0.5 &amp; b &gt; &quot;c&quot; &apos;d&apos;");
}

TEST(XmlText, WhatXmlCannotCarryBecomesTheReplacementCharacter) {
  EXPECT_EQ(xml_escape(std::string("a\x01" "b\x7F", 4)), "a\xEF\xBF\xBD" "b\xEF\xBF\xBD");
  EXPECT_EQ(xml_escape("\xFF"), "\xEF\xBF\xBD");              // invalid UTF-8
  EXPECT_EQ(xml_escape("\xEF\xBF\xBE"), "\xEF\xBF\xBD");      // U+FFFE
  EXPECT_EQ(xml_escape("tab\tline\n"), "tab\tline\n");        // kept
  EXPECT_EQ(xml_escape("cr\r"), "cr&#13;");
  EXPECT_EQ(xml_escape("\xC3\xA9t\xC3\xA9 \xE2\x86\x92"), "\xC3\xA9t\xC3\xA9 \xE2\x86\x92");  // été →
}
