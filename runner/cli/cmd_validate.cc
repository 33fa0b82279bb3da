// finwing validate MODEL.xml...: load, list plugin instances with their
// resolved parameters, exit 0; or one message naming file, instance and key.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "runner/run/model_description.h"

namespace finwing::cli {

void AddValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "validate", "Load models and print their plugin instances and units");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("models", *files, "MJCF files")->required();
  cmd->callback([files] { run::DescribeModels(*files, std::cout); });
}

}  // namespace finwing::cli
