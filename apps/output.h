// Writing outputs all-or-nothing: a file appears only once it is completely written.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace flowcert::app {

/// Writes to `path` ("-" = stdout) through a temporary file renamed into place on success.
void write_output(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace flowcert::app
