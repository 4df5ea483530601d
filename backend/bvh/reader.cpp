#include "backend/bvh/reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace zebc::bvh {
namespace {

// Deeper nesting than this is refused rather than risking the stack.
constexpr int kMaxDepth = 512;

struct Failure {
  std::size_t line;
  std::string message;
};

// A whitespace tokenizer that knows the line of every token and can also hand
// out the rest of a line (the motion block is read one frame row per line).
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::size_t line() const { return line_; }

  // The next token, or empty at end of input; `token_line` is its line.
  std::string_view next() {
    skip_space();
    std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    token_line = line_;
    return text_.substr(start, pos_ - start);
  }

  std::string_view peek() {
    std::size_t pos = pos_, line = line_;
    std::string_view t = next();
    pos_ = pos;
    line_ = line;
    return t;
  }

  // Skips blank lines, then returns the next non-blank line (without its
  // newline) and its number; false at end of input.
  bool next_line(std::string_view& out, std::size_t& out_line) {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view l = text_.substr(pos_, end - pos_);
      std::size_t this_line = line_;
      pos_ = end < text_.size() ? end + 1 : end;
      ++line_;
      if (l.find_first_not_of(" \t\r\f\v") == std::string_view::npos) continue;
      out = l;
      out_line = this_line;
      return true;
    }
    return false;
  }

  // Moves to the start of the next line (the rest of the current one must be blank).
  void finish_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      if (!is_space(text_[pos_]))
        throw Failure{line_, fmt::format("unexpected `{}` after the frame time", rest_token())};
      ++pos_;
    }
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }

  std::size_t token_line = 1;

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  std::string_view rest_token() {
    std::size_t start = pos_;
    std::size_t end = start;
    while (end < text_.size() && !is_space(text_[end])) ++end;
    return text_.substr(start, end - start);
  }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

std::string shown(std::string_view token) {
  if (token.empty()) return "end of file";
  if (token.size() > 40) return fmt::format("`{}...`", token.substr(0, 40));
  return fmt::format("`{}`", token);
}

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

class Parser {
 public:
  explicit Parser(std::string_view text) : scan_(text) {}

  Bvh run() {
    expect("HIERARCHY");
    std::string_view t = scan_.next();
    if (t != "ROOT") throw Failure{scan_.token_line, fmt::format("expected `ROOT`, found {}", shown(t))};
    std::size_t root_line = scan_.token_line;
    joint(JointId(), 0);
    t = scan_.next();
    if (t == "ROOT" || t == "JOINT") {
      std::string second{scan_.next()};
      throw Failure{scan_.token_line,
                    fmt::format("a second root `{}` (the first, `{}`, is at line {}): only one "
                                "skeleton per file is supported",
                                second, doc_.joints[JointId{0}].name, root_line)};
    }
    if (t != "MOTION") throw Failure{scan_.token_line, fmt::format("expected `MOTION`, found {}", shown(t))};
    motion();
    return std::move(doc_);
  }

 private:
  void expect(std::string_view word) {
    std::string_view t = scan_.next();
    if (t != word) throw Failure{scan_.token_line, fmt::format("expected `{}`, found {}", word, shown(t))};
  }

  double number(std::string_view what) {
    std::string_view t = scan_.next();
    double v = 0;
    if (!parse_double(t, v))
      throw Failure{scan_.token_line, fmt::format("expected a number ({}), found {}", what, shown(t))};
    return v;
  }

  Eigen::Vector3d offset() {
    expect("OFFSET");
    Eigen::Vector3d o;
    for (int i = 0; i < 3; ++i) o[i] = number("an OFFSET coordinate");
    return o;
  }

  void joint(JointId parent, int depth) {
    if (depth > kMaxDepth)
      throw Failure{scan_.token_line, fmt::format("joints nested deeper than {} levels", kMaxDepth)};
    std::string_view name = scan_.next();
    std::size_t name_line = scan_.token_line;
    if (name.empty() || name == "{")
      throw Failure{name_line, fmt::format("expected a joint name, found {}", shown(name))};
    if (doc_.find(name))
      throw Failure{name_line, fmt::format("joint `{}` is defined twice", name)};
    expect("{");
    Eigen::Vector3d off = offset();
    std::vector<Channel> channels;
    if (scan_.peek() == "CHANNELS") {
      scan_.next();
      std::string_view count_token = scan_.next();
      std::size_t count_line = scan_.token_line;
      int count = -1;
      auto [ptr, ec] = std::from_chars(count_token.data(), count_token.data() + count_token.size(), count);
      if (ec != std::errc() || ptr != count_token.data() + count_token.size() || count < 0 || count > 6)
        throw Failure{count_line, fmt::format("expected a channel count from 0 to 6, found {}", shown(count_token))};
      for (int i = 0; i < count; ++i) {
        std::string_view c = scan_.next();
        auto ch = channel_from_name(c);
        if (!ch) throw Failure{scan_.token_line, fmt::format("unknown channel {} (expected e.g. `Zrotation`)", shown(c))};
        for (Channel seen : channels)
          if (seen == *ch) throw Failure{scan_.token_line, fmt::format("channel `{}` listed twice", c)};
        channels.push_back(*ch);
      }
    }
    JointId id = add_joint(doc_, std::string(name), parent, off, std::move(channels));
    for (;;) {
      std::string_view t = scan_.next();
      if (t == "}") return;
      if (t == "JOINT") {
        joint(id, depth + 1);
      } else if (t == "End") {
        std::string_view site = scan_.next();
        if (site != "Site") throw Failure{scan_.token_line, fmt::format("expected `Site` after `End`, found {}", shown(site))};
        if (doc_.joints[id].end_site)
          throw Failure{scan_.token_line, fmt::format("joint `{}` has two End Sites", doc_.joints[id].name)};
        expect("{");
        Eigen::Vector3d site_offset = offset();
        expect("}");
        doc_.joints[id].end_site = site_offset;
      } else {
        throw Failure{scan_.token_line,
                      fmt::format("expected `JOINT`, `End Site` or `}}` in joint `{}`, found {}",
                                  doc_.joints[id].name, shown(t))};
      }
    }
  }

  void motion() {
    expect("Frames:");
    std::string_view t = scan_.next();
    std::size_t frames = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), frames);
    if (ec != std::errc() || ptr != t.data() + t.size())
      throw Failure{scan_.token_line, fmt::format("expected a frame count, found {}", shown(t))};
    expect("Frame");
    expect("Time:");
    doc_.frame_time = number("the frame time");
    if (doc_.frame_time <= 0)
      throw Failure{scan_.token_line, "the frame time must be positive"};
    scan_.finish_line();
    doc_.frame_count = frames;
    const std::size_t width = doc_.channel_count;
    if (width == 0) return;  // no channels: nothing to read per frame
    doc_.values.reserve(std::min<std::size_t>(frames, 1u << 20) * width);
    std::string_view row;
    std::size_t row_line = 0;
    for (std::size_t f = 0; f < frames; ++f) {
      if (!scan_.next_line(row, row_line))
        throw Failure{scan_.line(), fmt::format("the file ends after {} of its {} frames", f, frames)};
      std::size_t count = 0;
      std::size_t i = 0;
      while (i < row.size()) {
        while (i < row.size() && (row[i] == ' ' || row[i] == '\t' || row[i] == '\r')) ++i;
        if (i >= row.size()) break;
        std::size_t j = i;
        while (j < row.size() && row[j] != ' ' && row[j] != '\t' && row[j] != '\r') ++j;
        std::string_view tok = row.substr(i, j - i);
        double v = 0;
        if (!parse_double(tok, v))
          throw Failure{row_line, fmt::format("frame {}: expected a number, found {}", f + 1, shown(tok))};
        if (count < width) doc_.values.push_back(v);
        ++count;
        i = j;
      }
      if (count != width)
        throw Failure{row_line, fmt::format("frame {} has {} values, expected {} (one per channel)", f + 1, count, width)};
    }
    if (scan_.next_line(row, row_line))
      throw Failure{row_line, fmt::format("more motion rows than the {} frames announced", frames)};
  }

  Scanner scan_;
  Bvh doc_;
};

}  // namespace

Bvh read_bvh_text(std::string_view text) {
  try {
    return Parser(text).run();
  } catch (const Failure& f) {
    throw DataError("", f.message, f.line);
  } catch (const std::bad_alloc&) {
    throw DataError("", "out of memory");
  }
}

Bvh read_bvh_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError("", "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw DataError("", "cannot read the file");
  return read_bvh_text(ss.str());
}

std::string format_error(const std::string& file, const DataError& e) {
  if (e.line() == 0) return fmt::format("{}: error: {}", file, e.what());
  return fmt::format("{}:{}: error: {}", file, e.line(), e.what());
}

}  // namespace zebc::bvh
