// flowcert: the one program (DESIGN.md, "Command-line conventions").
#include "flowcert/apps/commands.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/point_io.h"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"FlowCert: exact flow-complex engine and thesis theorem checker"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "flowcert " FLOWCERT_VERSION);
  std::vector<std::pair<CLI::App*, flowcert::app::Command>> commands;
  auto add = [&](flowcert::app::Command (*registrar)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    flowcert::app::Command run = registrar(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(flowcert::app::register_critical);
  add(flowcert::app::register_prove);
  add(flowcert::app::register_homology);
  add(flowcert::app::register_flow);
  add(flowcert::app::register_stable);
  add(flowcert::app::register_complex);
  add(flowcert::app::register_unstable);
  add(flowcert::app::register_sample);
  add(flowcert::app::register_certify);
  add(flowcert::app::register_surface);
  add(flowcert::app::register_check);
  add(flowcert::app::register_classify);
  add(flowcert::app::register_bounds);
  add(flowcert::app::register_figure);
  add(flowcert::app::register_export);
  add(flowcert::app::register_report);
  add(flowcert::app::register_merge);
  add(flowcert::app::register_reconstruct);
  add(flowcert::app::register_diagnose);
  add(flowcert::app::register_core);
  add(flowcert::app::register_wrap);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "flowcert: error: " << e.what() << " (see flowcert --help)\n";
    return 2;
  }
  // Outputs are staged while the command runs and committed only when it returns (apps/output.h):
  // an error leaves nothing written.
  try {
    flowcert::app::check_distinct_outputs();
    for (auto& [subcommand, run] : commands)
      if (subcommand->parsed()) {
        const int code = run();
        flowcert::app::commit_outputs();
        return code;
      }
    std::cerr << "flowcert: no subcommand\n";
    return 2;
  } catch (const flowcert::InputError& e) {
    flowcert::app::discard_outputs();
    std::cerr << "flowcert: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    flowcert::app::discard_outputs();
    std::cerr << "flowcert: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    flowcert::app::discard_outputs();
    std::cerr << "flowcert: error: out of memory (the input or an option asks for more than this machine has)\n";
    return 2;
  } catch (const std::exception& e) {
    flowcert::app::discard_outputs();
    std::cerr << "flowcert: internal error: " << e.what() << "\n";
    return 1;
  }
}
