#include "runner/requests/requests.h"

#include <cmath>

#include "models/files/fish_model_file.h"
#include "models/files/ornithopter_model_file.h"
#include "runner/run/model_run.h"
#include "runner/sweep/experiment_sweep.h"
#include "runner/tunnel/tunnel_sweep.h"

namespace finwing::requests {
namespace {

const char* KindName(KeyKind kind) {
  switch (kind) {
    case KeyKind::kNumber:
      return "number";
    case KeyKind::kWhole:
      return "whole";
    case KeyKind::kChoice:
      return "choice";
    case KeyKind::kFlag:
      return "flag";
    case KeyKind::kText:
      break;
  }
  return "text";
}

// A bound as JSON: null for an infinite one.
nlohmann::json Bound(double v) {
  return std::isinf(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

}  // namespace

const std::vector<Request>& AllRequests() {
  static const std::vector<Request> requests = {
      {"fish", &fish::FishModelKeys().decls()},
      {"ornithopter", &ornithopter::OrnithopterModelKeys().decls()},
      {"run", &run::ModelRunKeys().decls()},
      {"sweep", &sweep::SweepKeys().decls()},
      {"tunnel", &tunnel::TunnelKeys().decls()},
  };
  return requests;
}

const std::vector<KeyDecl>& RequestKeysOf(const std::string& name) {
  std::string known;
  for (const auto& r : AllRequests()) {
    if (r.name == name) return *r.keys;
    known += (known.empty() ? "" : ", ") + r.name;
  }
  throw ConfigError("no request '" + name + "' (known: " + known + ")");
}

nlohmann::json KeysJson(const std::vector<KeyDecl>& keys) {
  nlohmann::json out = nlohmann::json::array();
  for (const KeyDecl& d : keys) {
    nlohmann::json key = {{"name", d.name},
                          {"option", d.Option()},
                          {"kind", KindName(d.kind)},
                          {"unit", d.unit},
                          {"expected", d.Expected()},
                          {"default", d.fallback},
                          {"unset", d.unset},
                          {"required", d.required},
                          {"help", d.help}};
    if (d.kind == KeyKind::kNumber || d.kind == KeyKind::kWhole) {
      key["range"] = {Bound(d.range.lo), Bound(d.range.hi)};
    }
    if (d.kind == KeyKind::kChoice) key["choices"] = d.choices;
    out.push_back(key);
  }
  return out;
}

}  // namespace finwing::requests
