#pragma once
// The header generator: writes a Program as a standalone C++17 header with a
// branch-free `constexpr evaluate`. It reads the flat IR only.

#include <stdexcept>
#include <string>

#include "fuzzy/engine/program.hpp"

namespace fuzzy {

struct CodegenOptions {
  std::string name_space;       ///< empty: the system's name
  std::string scalar = "double";  ///< "double" or "float"
  std::string version;          ///< the generator's version, stamped in the header
};

/// A program the generator cannot write (a name C++ cannot use, say).
struct CodegenError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The header's text. Deterministic: the same program and options give the
/// same bytes. Throws CodegenError.
[[nodiscard]] std::string generate_header(const Program& program, const CodegenOptions& options);

}  // namespace fuzzy
