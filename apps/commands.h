// Subcommands of the `flowcert` program. Each registers itself on the CLI11 app and returns
// the callback that runs it; exit codes: 0 work done, 2 bad input or usage, 1 internal error.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace flowcert::app {

using Command = std::function<int()>;

Command register_critical(CLI::App& app);
Command register_prove(CLI::App& app);
Command register_homology(CLI::App& app);
Command register_flow(CLI::App& app);
Command register_stable(CLI::App& app);
Command register_complex(CLI::App& app);
Command register_unstable(CLI::App& app);
Command register_sample(CLI::App& app);
Command register_certify(CLI::App& app);
Command register_surface(CLI::App& app);
Command register_check(CLI::App& app);
Command register_classify(CLI::App& app);
Command register_bounds(CLI::App& app);
Command register_figure(CLI::App& app);
Command register_export(CLI::App& app);
Command register_report(CLI::App& app);
Command register_merge(CLI::App& app);
Command register_reconstruct(CLI::App& app);
Command register_diagnose(CLI::App& app);
Command register_core(CLI::App& app);
Command register_wrap(CLI::App& app);

}  // namespace flowcert::app
