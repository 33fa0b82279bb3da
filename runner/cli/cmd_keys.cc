// finwing keys [REQUEST] [--markdown | --json]: the keys of each request
// (runner/requests/requests.h), as the docs' tables show them.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "runner/requests/requests.h"

namespace finwing::cli {
namespace {

struct KeysCli {
  std::string request;
  bool markdown = false;
  bool json = false;
};

void PrintKeys(const std::string& name, const std::vector<KeyDecl>& keys,
               const KeysCli& c) {
  if (c.json) {
    std::cout << requests::KeysJson(keys).dump(2) << "\n";
    return;
  }
  if (c.markdown) {
    std::cout << KeysMarkdown(keys);
    return;
  }
  std::cout << name << ":\n";
  for (const KeyDecl& d : keys) {
    std::cout << "  " << d.name << "  " << d.HelpLine() << "\n";
  }
}

}  // namespace

void AddKeysCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "keys",
      "List the keys of a command's request: option, range, unit, default "
      "(Python takes the same keys as keyword arguments)");
  auto c = std::make_shared<KeysCli>();
  cmd->add_option("request", c->request,
                  "A command (tunnel, ...); none: every one");
  auto* markdown =
      cmd->add_flag("--markdown", c->markdown, "The table of docs/cli.md");
  cmd->add_flag("--json", c->json,
                "JSON, as finwing.request_keys gives it (every request: an "
                "object by name)")
      ->excludes(markdown);
  cmd->callback([c] {
    if (!c->request.empty()) {
      PrintKeys(c->request, requests::RequestKeysOf(c->request), *c);
      return;
    }
    if (c->json) {
      nlohmann::json all = nlohmann::json::object();
      for (const auto& r : requests::AllRequests()) {
        all[r.name] = requests::KeysJson(*r.keys);
      }
      std::cout << all.dump(2) << "\n";
      return;
    }
    for (const auto& r : requests::AllRequests())
      PrintKeys(r.name, *r.keys, *c);
  });
}

}  // namespace finwing::cli
