#pragma once
// Writing a result file so that a failure loses nothing: the text goes to a
// temporary file beside the target, which is renamed over it only once it is
// whole. Readers see the old file or the new one, never a part of either.

#include <string>

namespace fuzzy {

/// Writes `text` to `path` through a temporary file in the same folder and a
/// rename. On any error, thrown or returned from the system, the temporary file
/// is removed and `path` is left as it was; errors the system reports throw
/// std::runtime_error ("PATH: error: cannot write: why"). A file replaced keeps
/// its permissions; a new one is readable by all. "-" is stdout.
///
/// With the environment variable FUZZC_INJECT_FAULT=write it throws
/// std::logic_error once the temporary file is written, before the rename: the
/// tests of the programs' internal-error path use it to show that such an error
/// leaves no file behind.
void write_atomically(const std::string& path, const std::string& text);

}  // namespace fuzzy
