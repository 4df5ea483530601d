#include "frontend/diagnostics/load_error.h"

#include "frontend/diagnostics/messages.h"

namespace zebc::diag {

Diagnostic cannot_read(const LoadError& error) {
  switch (error.kind) {
    case LoadErrorKind::NotFound: return msg::FileNotFoundReason(std::nullopt, error.path, error.reason);
    case LoadErrorKind::IsDirectory: return msg::FileIsDirectoryReason(std::nullopt, error.path, error.reason);
    case LoadErrorKind::Unreadable:
    case LoadErrorKind::TooLarge: break;
  }
  return msg::FileUnreadableReason(std::nullopt, error.path, error.reason);
}

}  // namespace zebc::diag
