// Atomic replacement of a file: the content goes to a temporary file in the same folder,
// is flushed to disk (fsync), and is renamed over the target, so that a save interrupted at
// any moment leaves either the old file or the new one, never a mix.
#pragma once
#include <string>

namespace scaffold::core {

// Throws std::runtime_error naming the path on failure; the target is then untouched.
void writeFileAtomic(const std::string& path, const std::string& content);

}  // namespace scaffold::core
