// File output that never leaves a partial or corrupt file behind.
#pragma once

#include <string>

namespace aerobat::io {

/// Writes `content` to `path` atomically: to a temporary file in the same directory, then renamed over
/// `path`. On failure nothing at `path` changes.
/// @throws aerobat::InputError naming the path if it cannot be written (missing directory, permissions)
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace aerobat::io
