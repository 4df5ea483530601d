// The Language Server Protocol's base protocol over file descriptors: each
// message is `Content-Length: N` (other headers are read and ignored), an
// empty line, then N bytes of JSON. Raw reads and writes on the descriptors
// (no stdio buffers, no text-mode translation), so nothing but whole frames
// ever reaches the client.
//
// Bad input never hangs or crashes the reader: a header block without a
// valid Content-Length is returned as an error frame, junk before a header
// (the tail of a message whose length was wrong) is skipped up to the next
// `Content-Length:` (so is a Content-Length over kMaxBody, taken for a
// broken header rather than waited for), and input that ends inside a
// message is the end of the input.
#pragma once

#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace zebc::lsp {

inline constexpr std::size_t kMaxBody = 64u << 20;  // 64 MiB: far beyond any sign file
inline constexpr std::size_t kMaxHeaderLine = 8192;

struct Frame {
  std::string body;
  std::optional<std::string> error;  // the header was bad (what was wrong); no body
};

class FrameReader {
 public:
  explicit FrameReader(int fd) : fd_(fd) {}
  // The next frame, or nullopt at the end of the input, or once `stop` is
  // set (checked every 100 ms while waiting for bytes).
  std::optional<Frame> next(const std::atomic<bool>* stop = nullptr);

 private:
  // More bytes into buffer_; false at the end of the input or on stop.
  bool fill(const std::atomic<bool>* stop);
  // The next line without its `\r\n` or `\n`; nullopt at the end of the input.
  std::optional<std::string> line(const std::atomic<bool>* stop);
  std::optional<Frame> body(std::size_t length, const std::atomic<bool>* stop);
  void compact();

  int fd_;
  std::string buffer_;
  std::size_t pos_ = 0;
};

class FrameWriter {
 public:
  explicit FrameWriter(int fd) : fd_(fd) {}
  // Writes one whole frame; several threads may call it (frames never
  // interleave). False once the client has gone away.
  bool write(std::string_view body);

 private:
  bool write_all(std::string_view bytes);
  std::mutex mutex_;
  int fd_;
  bool broken_ = false;
};

}  // namespace zebc::lsp
