// File helpers. Every output file is written atomically: into a temporary file beside the
// target, flushed and closed, then renamed over it. A failed command never leaves a partial file.
#ifndef SHIPFIT_CORE_FILE_H_
#define SHIPFIT_CORE_FILE_H_

#include <string>

namespace shipfit {

// Writes `content` to `path` atomically. With keep_backup, an existing `path` is first copied to
// `path.bak`. @throws InputError when the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content, bool keep_backup = false);

// Reads a whole file. @throws InputError naming the file when it cannot be read.
std::string ReadFile(const std::string& path);

}  // namespace shipfit

#endif  // SHIPFIT_CORE_FILE_H_
