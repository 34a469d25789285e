// The outputs of one command, checked before any work and written all-or-nothing (issue
// [hostile]; DESIGN.md "Command-line conventions").
//
// * Every output option is declared with `add_output_option` (a file) or
//   `add_output_directory_option` (a folder of files). Its path is checked when the command line
//   is parsed, before any work: '-' (stdout), a new file in an existing writable directory, or an
//   existing *regular* writable file. A symbolic link, FIFO, device, socket or directory given as
//   an output file is refused (exit 2, the message names the option): FlowCert never replaces
//   one by a regular file.
// * `check_distinct_outputs` (called by main after parsing) refuses two outputs to one place:
//   the same file, or stdout twice.
// * `write_output` stages: a file is written to a temporary file beside its target, stdout text
//   to a buffer. `commit_outputs` (main, when the command has returned) moves every staged file
//   into place and then prints the stdout buffers; `discard_outputs` (main, on an error) removes
//   the temporaries and any folder `prepare_output_directory` created. An error therefore leaves
//   no output at all, and a command's files appear together.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <ostream>
#include <string>

namespace flowcert::app {

/// An option whose value is an output file path ('-' = stdout).
CLI::Option* add_output_option(CLI::App* command, const std::string& name, std::string& path,
                               const std::string& help);
/// An option whose value is a folder FlowCert writes files into (created if missing).
CLI::Option* add_output_directory_option(CLI::App* command, const std::string& name, std::string& path,
                                         const std::string& help);

/// Why `path` cannot be an output file (empty: it can).
std::string output_file_problem(const std::string& path);
/// Why `path` cannot be an output folder (empty: it can).
std::string output_directory_problem(const std::string& path);

/// Throws InputError if two declared outputs of the parsed command name one place.
void check_distinct_outputs();

/// Stages `path` ("-" = stdout) for commit_outputs(); throws InputError if it cannot be staged.
void write_output(const std::string& path, const std::function<void(std::ostream&)>& write);
/// Creates `path` (and parents) if missing; a folder created here is removed by discard_outputs.
void prepare_output_directory(const std::string& path);

/// Moves every staged output into place, then prints the staged stdout text.
void commit_outputs();
/// Removes every staged temporary (and folders prepare_output_directory created): nothing written.
void discard_outputs();

}  // namespace flowcert::app
