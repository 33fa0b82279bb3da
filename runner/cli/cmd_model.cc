// finwing model fish | ornithopter: write the MJCF model of a multi-link
// fish from a morphology (preset, TOML file, key=value overrides), or of
// the Ch. 5 ornithopter in a wind tunnel from its design parameters (Table
// 5.1 defaults).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "models/files/fish_model_file.h"
#include "models/files/ornithopter_model_file.h"
#include "runner/output/cli_keys.h"

namespace finwing::cli {
namespace {

void Print(const mjcf::WrittenModel& model) {
  std::cout << model.text;
  std::cerr << model.report;
}

void AddFish(CLI::App& model) {
  auto* fish = model.add_subcommand(
      "fish", "A multi-link fish (Sec. 3.2) from a morphology (Fig. 3.14)");
  auto r = std::make_shared<fish::FishModelRequest>();
  auto keys = std::make_shared<output::KeyTexts>();
  output::AddKeyOptions(fish, fish::FishModelKeys().decls(), keys);
  fish->add_option("--set", r->set,
                   "Morphology keys key=value (e.g. beta_f=0.3,0.3; "
                   "docs/models.md)")
      ->expected(1, -1);
  fish->add_option("--gait", r->gait, "Default gait of the model, key=value")
      ->expected(1, -1);
  fish->callback([r, keys] {
    fish::FishModelKeys().Read(*keys, r.get());
    Print(fish::WriteFishModel(*r));
  });
}

// The options as given, without --out, for the file's comment (so that the
// same options give the same file wherever it is written).
std::string GivenOptions(const CLI::App& cmd) {
  std::string text;
  for (const CLI::Option* opt : cmd.get_options()) {
    if (opt->count() == 0 || opt->get_name() == "--out" ||
        opt->get_name() == "--help") {
      continue;
    }
    text += " " + opt->get_name();
    const auto results = opt->results();
    if (opt->get_expected_max() == 0) continue;  // a flag
    std::string joined;
    for (const auto& r : results) joined += (joined.empty() ? "" : ",") + r;
    text += " " + joined;
  }
  return text;
}

void AddOrnithopter(CLI::App& model) {
  auto* cmd = model.add_subcommand(
      "ornithopter",
      "The Ch. 5 ornithopter on a sting in a wind tunnel (Table 5.1)");
  auto keys = std::make_shared<output::KeyTexts>();
  output::AddKeyOptions(cmd, ornithopter::OrnithopterModelKeys().decls(), keys);
  cmd->callback([keys, cmd] {
    ornithopter::OrnithopterModelRequest request;
    ornithopter::OrnithopterModelKeys().Read(*keys, &request);
    request.design.comment = "finwing model ornithopter" + GivenOptions(*cmd);
    Print(ornithopter::WriteOrnithopterModel(request));
  });
}

}  // namespace

void AddModelCommand(CLI::App& app) {
  auto* model = app.add_subcommand("model", "Write MJCF models");
  model->require_subcommand(1);
  AddFish(*model);
  AddOrnithopter(*model);
}

}  // namespace finwing::cli
