#include "runner/tunnel/mjcf_text.h"

#include <sstream>
#include <vector>

#include "plugins/host/config.h"

namespace finwing::tunnel {
namespace {

bool Space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// [begin, end) of the value of attribute `attr` of the tag that starts at
// tag_begin ("<text") and ends before tag_end ('>'), or npos: the attributes
// are read in order, so text inside other values never matches.
std::pair<size_t, size_t> AttributeValue(const std::string& xml,
                                         size_t tag_begin, size_t tag_end,
                                         const std::string& attr) {
  size_t q = tag_begin + 5;  // past "<text"
  while (q < tag_end) {
    while (q < tag_end && Space(xml[q])) ++q;
    const size_t name_begin = q;
    while (q < tag_end && !Space(xml[q]) && xml[q] != '=') ++q;
    const size_t name_end = q;
    while (q < tag_end && Space(xml[q])) ++q;
    if (q >= tag_end || xml[q] != '=') break;
    ++q;
    while (q < tag_end && Space(xml[q])) ++q;
    if (q >= tag_end || (xml[q] != '"' && xml[q] != '\'')) break;
    const size_t close = xml.find(xml[q], q + 1);
    if (close == std::string::npos || close >= tag_end) break;
    if (xml.compare(name_begin, name_end - name_begin, attr) == 0 &&
        name_end - name_begin == attr.size()) {
      return {q + 1, close};
    }
    q = close + 1;
  }
  return {std::string::npos, 0};
}

struct Found {
  size_t begin = std::string::npos, end = 0;  // of the data value
};

Found FindData(const std::string& xml, const std::string& name,
               const std::string& label) {
  std::vector<Found> found;
  size_t pos = 0;
  while ((pos = xml.find("<text", pos)) != std::string::npos) {
    if (pos + 5 >= xml.size() || !Space(xml[pos + 5])) {  // <texture ...
      pos += 5;
      continue;
    }
    const size_t tag_end = xml.find('>', pos);
    if (tag_end == std::string::npos) break;
    const auto [nb, ne] = AttributeValue(xml, pos, tag_end, "name");
    if (nb != std::string::npos && xml.compare(nb, ne - nb, name) == 0 &&
        ne - nb == name.size()) {
      const auto [db, de] = AttributeValue(xml, pos, tag_end, "data");
      if (db == std::string::npos) {
        throw ConfigError(label + ": <text name=\"" + name +
                          "\"> has no data attribute");
      }
      found.push_back({db, de});
    }
    pos = tag_end;
  }
  if (found.size() != 1) {
    throw ConfigError(label + ": expected one <text name=\"" + name +
                      "\" data=\"...\"/>, found " +
                      std::to_string(found.size()));
  }
  return found.front();
}

}  // namespace

std::string CustomTextData(const std::string& xml, const std::string& name,
                           const std::string& label) {
  const Found f = FindData(xml, name, label);
  return xml.substr(f.begin, f.end - f.begin);
}

std::string WithCustomTextData(const std::string& xml, const std::string& name,
                               const std::string& data,
                               const std::string& label) {
  const Found f = FindData(xml, name, label);
  return xml.substr(0, f.begin) + data + xml.substr(f.end);
}

std::map<std::string, std::string> ParseData(const std::string& data) {
  std::map<std::string, std::string> out;
  std::istringstream in(data);
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    out[token.substr(0, eq)] =
        eq == std::string::npos ? "" : token.substr(eq + 1);
  }
  return out;
}

std::string FormatData(const std::map<std::string, std::string>& pairs) {
  std::string out;
  for (const auto& [k, v] : pairs) {
    out += (out.empty() ? "" : " ") + k + (v.empty() ? "" : "=" + v);
  }
  return out;
}

}  // namespace finwing::tunnel
