#include "plugins/config/request_keys.h"

namespace finwing {
namespace {

std::string Joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

std::string Default(const KeyDecl& d) {
  if (d.required) return "required";
  if (!d.unset.empty()) return d.unset;
  if (d.fallback.empty()) return "none";
  return d.fallback;
}

}  // namespace

std::string KeyDecl::Option() const {
  std::string option = name;
  for (char& c : option) {
    if (c == '_') c = '-';
  }
  if (positional) return option;
  // A flag that is on by default is turned off.
  return (kind == KeyKind::kFlag && fallback == "true" ? "--no-" : "--") +
         option;
}

std::string KeyDecl::Expected() const {
  switch (kind) {
    case KeyKind::kNumber: {
      const std::string in =
          " in " + range.ToString() + (unit.empty() ? "" : " " + unit);
      if (count == 1) return "a number" + in;
      if (count == 0) return "a list of numbers" + in;
      return std::to_string(count) + " numbers" + in;
    }
    case KeyKind::kWhole:  // as Config::WholeNumber writes it
      return "a whole number in [" +
             std::to_string(static_cast<long>(range.lo)) + ", " +
             std::to_string(static_cast<long>(range.hi)) + "]";
    case KeyKind::kChoice:
      return "one of {" + Joined(choices) + "}";
    case KeyKind::kFlag:
      return "true or false";
    case KeyKind::kText:
      break;
  }
  if (!form.empty()) return form;
  return required ? "a non-empty text" : "a text";
}

std::string KeyDecl::HelpLine() const {
  std::string line = help;
  if (kind != KeyKind::kText && kind != KeyKind::kFlag) {
    line += "; " + Expected();
  }
  return line + " (" + Default(*this) + ")";
}

std::string KeysMarkdown(const std::vector<KeyDecl>& keys) {
  std::string text =
      "| key | option | value | default | meaning |\n"
      "|---|---|---|---|---|\n";
  for (const auto& d : keys) {
    text += "| `" + d.name + "` | `" + d.Option() + "` | " + d.Expected() +
            " | " + Default(d) + " | " + d.help + " |\n";
  }
  return text;
}

}  // namespace finwing
