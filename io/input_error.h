// The one error type of bad input (a file, an option, a surface spec): every layer above kernel/
// throws it, and the program turns it into one message and exit status 2 (apps/output.h).
#pragma once

#include <stdexcept>

namespace flowcert {

/// Bad input: the message names the file and line. Programs exit with status 2 on it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flowcert
