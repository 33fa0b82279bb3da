// finwing attach MODEL.xml --spec SPEC.toml --out OUT.xml: finwing's fluid
// forces added to any MJCF model (docs/attach.md).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "assets/output_file.h"
#include "runner/attach/attach.h"

namespace finwing::cli {

void AddAttachCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "attach",
      "Add finwing's medium, foils, gait servo, downwash, added mass and "
      "buoyancy to any MJCF model");
  struct Args {
    std::string model, spec, out, foils, medium;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("model", a->model, "MJCF file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--spec", a->spec,
                  "TOML file of what to add (docs/attach.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "the new MJCF file")->required();
  cmd->add_option("--foils", a->foils,
                  "'all' (every moving body with a geom) or BODY,BODY,...; "
                  "replaces [foils] bodies");
  cmd->add_option("--medium", a->medium, "water or air; replaces [medium]")
      ->check(CLI::IsMember({"water", "air"}));
  cmd->callback([a] {
    assets::OutputFile out(a->out, "--out");
    attach::AttachSpec spec =
        a->spec.empty() ? attach::ParseAttachSpec(toml::table{}, "--foils")
                        : attach::ReadAttachSpec(a->spec);
    if (!a->medium.empty()) attach::SetMedium(spec, a->medium);
    if (!a->foils.empty()) attach::SetFoilBodies(spec, a->foils);
    const attach::AttachResult result = attach::Attach(a->model, spec);
    out.WriteAndCommit(result.xml);
    attach::PrintReport(result, std::cout);
    std::cout << "wrote " << a->out << "\n";
  });
}

}  // namespace finwing::cli
