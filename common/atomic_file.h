// Outputs are written to a temporary name in the destination's folder and
// renamed into place, so an interrupted run never leaves a partial file.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace ssao {

// Calls write(temporary_path), then renames the temporary over `path`. If
// write throws, the temporary is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write);

// Writes `text` atomically; a short write (a full disk) throws and leaves
// the old file in place.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

// A whole file's bytes; empty when it is absent or cannot be read (callers
// that compare files or fingerprint them treat both alike).
std::string read_file_text(const std::filesystem::path& path);

} // namespace ssao
