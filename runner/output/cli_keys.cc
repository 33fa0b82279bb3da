#include "runner/output/cli_keys.h"

namespace finwing::output {
namespace {

std::string TypeName(const KeyDecl& d) {
  switch (d.kind) {
    case KeyKind::kNumber:
      return "NUMBER";
    case KeyKind::kWhole:
      return "WHOLE";
    case KeyKind::kChoice:
      return "CHOICE";
    case KeyKind::kFlag:
    case KeyKind::kText:
      break;
  }
  return "TEXT";
}

}  // namespace

void AddKeyOptions(CLI::App* cmd, const std::vector<KeyDecl>& keys,
                   const std::shared_ptr<KeyTexts>& texts) {
  for (const KeyDecl& d : keys) {
    const std::string name = d.name;
    if (d.kind == KeyKind::kFlag) {
      const std::string value = d.fallback == "true" ? "false" : "true";
      cmd->add_flag_callback(
          d.Option(), [texts, name, value] { (*texts)[name] = value; }, d.help);
      continue;
    }
    auto* option = cmd->add_option_function<std::string>(
        d.Option(),
        [texts, name](const std::string& text) { (*texts)[name] = text; },
        d.HelpLine());
    option->type_name(TypeName(d));
    if (d.required) option->required();
  }
}

}  // namespace finwing::output
