// The source manager: line/column mapping and file loading errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "frontend/source/source_manager.h"
#include "frontend/source/utf8.h"

using namespace zebc;

TEST(SourceManager, MapsOffsetsToLinesAndColumns) {
  SourceManager sm;
  FileId f = sm.add_file("a.zbd", "ab\ncd\r\n\nxyz");
  EXPECT_EQ(sm.line_count(f), 4u);
  auto lc = sm.line_column(f, 0);
  EXPECT_EQ(lc.line, 1u);
  EXPECT_EQ(lc.column, 1u);
  lc = sm.line_column(f, 4);  // 'd'
  EXPECT_EQ(lc.line, 2u);
  EXPECT_EQ(lc.column, 2u);
  lc = sm.line_column(f, 8);  // 'x'
  EXPECT_EQ(lc.line, 4u);
  EXPECT_EQ(lc.column, 1u);
  EXPECT_EQ(sm.line_text(f, 2), "cd");  // \r stripped
  EXPECT_EQ(sm.line_text(f, 3), "");
  EXPECT_EQ(sm.line_text(f, 4), "xyz");
  // Past the end clamps to the end.
  lc = sm.line_column(f, 1000);
  EXPECT_EQ(lc.line, 4u);
  EXPECT_EQ(lc.column, 4u);
}

TEST(SourceManager, ColumnsCountCharactersNotBytes) {
  SourceManager sm;
  FileId f = sm.add_file("u.zbd", "\"\xC3\xA9t\xC3\xA9\" x");  // "été" x
  auto lc = sm.line_column(f, 8);  // x: byte 8, character 7
  EXPECT_EQ(lc.column, 7u);
  EXPECT_EQ(utf8::count_chars("\xC3\xA9\xFF"), 2u);  // invalid byte counts as one
}

TEST(SourceManager, Utf8ValidationFindsBadBytes) {
  EXPECT_EQ(utf8::first_invalid("abc\xE2\x82\xAC"), 6u);  // euro sign is valid
  EXPECT_EQ(utf8::first_invalid("ab\xC0\xAF"), 2u);       // overlong
  EXPECT_EQ(utf8::first_invalid("\xED\xA0\x80"), 0u);     // surrogate
  EXPECT_EQ(utf8::first_invalid("x\xE2\x82"), 1u);        // truncated
}

TEST(SourceManager, LoadsFilesAndNamesThemAsGiven) {
  auto path = std::filesystem::temp_directory_path() / ("zebc-sm-" + std::to_string(::getpid()) + ".zbd");
  {
    std::ofstream(path) << "USE \"x\"\n";
  }
  SourceManager sm;
  LoadResult r = sm.load_file(path.string());
  ASSERT_TRUE(r.file.has_value());
  EXPECT_EQ(sm.name(*r.file), path.string());
  EXPECT_EQ(sm.contents(*r.file), "USE \"x\"\n");
  std::filesystem::remove(path);
}

TEST(SourceManager, ReportsMissingFilesAndDirectories) {
  SourceManager sm;
  LoadResult missing = sm.load_file("/nonexistent/zebc/none.zbd");
  ASSERT_TRUE(missing.error.has_value());
  EXPECT_EQ(missing.error->kind, LoadErrorKind::NotFound);
  EXPECT_EQ(missing.error->path, "/nonexistent/zebc/none.zbd");
  LoadResult dir = sm.load_file(std::filesystem::temp_directory_path().string());
  ASSERT_TRUE(dir.error.has_value());
  EXPECT_EQ(dir.error->kind, LoadErrorKind::IsDirectory);
  EXPECT_EQ(sm.file_count(), 0u);
}

TEST(SourceManager, ReportsUnreadableFiles) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can read any file";
  auto path = std::filesystem::temp_directory_path() / ("zebc-noread-" + std::to_string(::getpid()) + ".zbd");
  { std::ofstream(path) << "x"; }
  std::filesystem::permissions(path, std::filesystem::perms::none);
  SourceManager sm;
  LoadResult r = sm.load_file(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(r.error.has_value());
  EXPECT_EQ(r.error->kind, LoadErrorKind::Unreadable);
}

// A translation's ranges map to the origin whose start is the last at or
// before theirs; a file that is no translation, or text before the first
// origin, maps to nothing.
TEST(SourceManager, ATranslationKnowsWhereItsTextCameFrom) {
  SourceManager sm;
  const FileId xml = sm.add_file("s.sigml", "<sigml/>");
  const SourceRange first{xml, 0, 1}, second{xml, 2, 3};
  const FileId zbd = sm.add_translation("s.sigml.zbd", "ab\ncd\nef\n", {{3, first}, {6, second}});
  EXPECT_EQ(sm.contents(zbd), "ab\ncd\nef\n");
  EXPECT_FALSE(sm.origin(SourceRange{zbd, 1, 2}).has_value());
  EXPECT_EQ(*sm.origin(SourceRange{zbd, 3, 4}), first);
  EXPECT_EQ(*sm.origin(SourceRange{zbd, 5, 6}), first);
  EXPECT_EQ(*sm.origin(SourceRange{zbd, 7, 8}), second);
  EXPECT_FALSE(sm.origin(SourceRange{xml, 0, 1}).has_value());
  EXPECT_FALSE(sm.origin(SourceRange{}).has_value());
}
