#include "tools/zebc/lsp_transport.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>

#include <fmt/format.h>

#include "tools/zebc/lsp_log.h"

namespace zebc::lsp {
namespace {

constexpr std::string_view kLengthHeader = "content-length:";

std::string lowercase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

// `Name: value` with a token for a name, as HTTP writes headers.
bool looks_like_header(std::string_view line) {
  const std::size_t colon = line.find(':');
  if (colon == 0 || colon == std::string_view::npos) return false;
  return std::all_of(line.begin(), line.begin() + static_cast<std::ptrdiff_t>(colon),
                     [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_'; });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The length of a Content-Length value: digits only, at most 12 of them.
std::optional<std::size_t> parse_length(std::string_view value) {
  value = trim(value);
  if (value.empty() || value.size() > 12) return std::nullopt;
  std::size_t n = 0;
  for (char c : value) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + static_cast<std::size_t>(c - '0');
  }
  return n;
}

}  // namespace

bool FrameReader::fill(const std::atomic<bool>* stop) {
  char chunk[65536];
  while (true) {
    if (stop != nullptr && stop->load()) return false;
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready < 0 && errno != EINTR) return false;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer_.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
}

void FrameReader::compact() {
  if (pos_ > 65536 && pos_ * 2 > buffer_.size()) {
    buffer_.erase(0, pos_);
    pos_ = 0;
  }
}

std::optional<std::string> FrameReader::line(const std::atomic<bool>* stop) {
  while (true) {
    const std::size_t nl = buffer_.find('\n', pos_);
    if (nl != std::string::npos) {
      std::string out = buffer_.substr(pos_, nl - pos_);
      pos_ = nl + 1;
      if (!out.empty() && out.back() == '\r') out.pop_back();
      compact();
      return out;
    }
    if (buffer_.size() - pos_ > kMaxHeaderLine) {
      // No header is this long: keep the tail, where a header may start.
      pos_ = buffer_.size() - kLengthHeader.size();
      compact();
    }
    if (!fill(stop)) return std::nullopt;
  }
}

std::optional<Frame> FrameReader::body(std::size_t length, const std::atomic<bool>* stop) {
  while (buffer_.size() - pos_ < length) {
    if (!fill(stop)) {
      log(fmt::format("the input ended {} bytes before the end of a message", length - (buffer_.size() - pos_)));
      return std::nullopt;
    }
  }
  Frame frame{buffer_.substr(pos_, length), {}};
  pos_ += length;
  compact();
  return frame;
}

std::optional<Frame> FrameReader::next(const std::atomic<bool>* stop) {
  std::optional<std::size_t> length;
  std::string problem;
  bool in_block = false;
  while (std::optional<std::string> l = line(stop)) {
    std::string_view text = *l;
    if (text.empty()) {
      if (!in_block) continue;  // blank lines between messages
      if (problem.empty() && length && *length > kMaxBody)
        return Frame{"", fmt::format("a Content-Length of {} bytes is over the limit of {}", *length, kMaxBody)};
      if (problem.empty() && length) return body(*length, stop);
      return Frame{"", problem.empty() ? "a message header without `Content-Length`" : problem};
    }
    // The tail of a message whose length was wrong runs into the next
    // header: skip to it.
    const std::size_t at = lowercase(text).find(kLengthHeader);
    if (at != std::string::npos && at > 0) {
      log(fmt::format("skipped {} bytes that are not a message header", at));
      text.remove_prefix(at);
    } else if (!in_block && !looks_like_header(text)) {
      log(fmt::format("skipped {} bytes that are not a message header", text.size()));
      continue;
    }
    in_block = true;
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos) {
      problem = fmt::format("a malformed header line `{}`", text.substr(0, 80));
    } else if (lowercase(text.substr(0, colon + 1)) == kLengthHeader) {
      length = parse_length(text.substr(colon + 1));
      if (!length) problem = fmt::format("an invalid Content-Length `{}`", trim(text.substr(colon + 1)).substr(0, 40));
    }
  }
  return std::nullopt;
}

bool FrameWriter::write_all(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

bool FrameWriter::write(std::string_view body) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (broken_) return false;
  std::string frame = fmt::format("Content-Length: {}\r\n\r\n", body.size());
  frame.append(body);
  if (!write_all(frame)) {
    broken_ = true;
    log("the client has gone away: cannot write to stdout");
  }
  return !broken_;
}

}  // namespace zebc::lsp
