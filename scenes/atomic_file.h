// Outputs are written to a temporary name in the destination's folder and
// renamed into place, so an interrupted run never leaves a partial file.
#pragma once

#include <filesystem>
#include <functional>

namespace ssao {

// Calls write(temporary_path), then renames the temporary over `path`. If
// write throws, the temporary is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write);

} // namespace ssao
