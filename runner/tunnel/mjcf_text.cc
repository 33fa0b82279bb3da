#include "runner/tunnel/mjcf_text.h"

#include <optional>
#include <utility>
#include <vector>

#include "models/generator/mjcf_common.h"
#include "plugins/config/config.h"

namespace finwing::tunnel {
namespace {

constexpr size_t npos = std::string::npos;

bool Space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string Unescape(const std::string& s) {
  static const std::pair<const char*, char> kEntities[] = {{"&amp;", '&'},
                                                           {"&lt;", '<'},
                                                           {"&gt;", '>'},
                                                           {"&quot;", '"'},
                                                           {"&apos;", '\''}};
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    bool replaced = false;
    if (s[i] == '&') {
      for (const auto& [entity, c] : kEntities) {
        if (s.compare(i, std::char_traits<char>::length(entity), entity) == 0) {
          out += c;
          i += std::char_traits<char>::length(entity) - 1;
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += s[i];
  }
  return out;
}

// One tag of the text: <name attr="..." ...>, </name> or <name .../>.
struct Tag {
  size_t begin = 0, end = 0;  // [begin, end) of "<...>"
  std::string name;
  bool closing = false, self_closing = false;
  std::vector<std::pair<std::string, std::string>> attributes;  // unescaped

  const std::string* Attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

// The next tag at or after `pos`, skipping comments, processing
// instructions, declarations and CDATA; false at the end of the text (or of
// a tag that never closes).
bool NextTag(const std::string& xml, size_t pos, Tag* tag) {
  while ((pos = xml.find('<', pos)) != npos) {
    const auto skip = [&](const char* open, const char* close) {
      if (xml.compare(pos, std::char_traits<char>::length(open), open) != 0) {
        return false;
      }
      const size_t e = xml.find(close, pos + 1);
      pos = e == npos ? xml.size() : e + std::char_traits<char>::length(close);
      return true;
    };
    if (skip("<!--", "-->") || skip("<![CDATA[", "]]>") || skip("<?", "?>") ||
        skip("<!", ">")) {
      continue;
    }
    Tag t;
    t.begin = pos;
    size_t q = pos + 1;
    if (q < xml.size() && xml[q] == '/') {
      t.closing = true;
      ++q;
    }
    const size_t name_begin = q;
    while (q < xml.size() && !Space(xml[q]) && xml[q] != '>' && xml[q] != '/') {
      ++q;
    }
    t.name = xml.substr(name_begin, q - name_begin);
    // Attributes up to '>' (quotes may hold '>').
    while (true) {
      while (q < xml.size() && Space(xml[q])) ++q;
      if (q >= xml.size()) return false;
      if (xml[q] == '>') break;
      if (xml[q] == '/') {
        t.self_closing = true;
        ++q;
        continue;
      }
      const size_t key_begin = q;
      while (q < xml.size() && !Space(xml[q]) && xml[q] != '=' &&
             xml[q] != '>' && xml[q] != '/') {
        ++q;
      }
      std::string key = xml.substr(key_begin, q - key_begin);
      while (q < xml.size() && Space(xml[q])) ++q;
      if (q < xml.size() && xml[q] == '=') {
        ++q;
        while (q < xml.size() && Space(xml[q])) ++q;
        if (q >= xml.size()) return false;
        if (xml[q] == '"' || xml[q] == '\'') {
          const size_t close = xml.find(xml[q], q + 1);
          if (close == npos) return false;
          t.attributes.emplace_back(std::move(key),
                                    Unescape(xml.substr(q + 1, close - q - 1)));
          q = close + 1;
        } else {
          const size_t value_begin = q;
          while (q < xml.size() && !Space(xml[q]) && xml[q] != '>') ++q;
          t.attributes.emplace_back(
              std::move(key),
              Unescape(xml.substr(value_begin, q - value_begin)));
        }
      } else if (!key.empty()) {
        t.attributes.emplace_back(std::move(key), "");
      } else {
        ++q;  // a stray character
      }
    }
    t.end = q + 1;
    *tag = std::move(t);
    return true;
  }
  return false;
}

// An instance found in <extension>.
struct Found {
  Tag open;                  // <instance ...> (or <instance .../>)
  size_t content_begin = 0;  // after the open tag
  size_t content_end = 0;    // at </instance> (= content_begin if empty)
  std::vector<Tag> configs;
};

std::vector<Found> FindInstances(const std::string& xml,
                                 const std::string& plugin,
                                 const std::string& instance) {
  std::vector<Found> found;
  std::vector<Tag> stack;  // the open elements
  Tag tag;
  size_t pos = 0;
  std::optional<Found> current;
  while (NextTag(xml, pos, &tag)) {
    pos = tag.end;
    if (tag.closing) {
      if (current && tag.name == "instance" && stack.size() == 4) {
        current->content_end = tag.begin;
        found.push_back(std::move(*current));
        current.reset();
      }
      if (!stack.empty()) stack.pop_back();
      continue;
    }
    // Where the tag sits: mujoco > extension > plugin > instance > config.
    const size_t depth = stack.size();
    const bool in_plugin = depth == 3 && stack[0].name == "mujoco" &&
                           stack[1].name == "extension" &&
                           stack[2].name == "plugin";
    if (in_plugin && tag.name == "instance") {
      const std::string* p = stack[2].Attribute("plugin");
      const std::string* n = tag.Attribute("name");
      if (p && *p == plugin && (instance.empty() || (n && *n == instance))) {
        Found f;
        f.open = tag;
        f.content_begin = f.content_end = tag.end;
        if (tag.self_closing) {
          found.push_back(std::move(f));
        } else {
          current = std::move(f);
        }
      }
    } else if (current && depth == 4 && tag.name == "config") {
      current->configs.push_back(tag);
    }
    if (!tag.self_closing) stack.push_back(tag);
  }
  return found;
}

Found FindOne(const std::string& xml, const std::string& plugin,
              const std::string& instance, const std::string& label) {
  std::vector<Found> found = FindInstances(xml, plugin, instance);
  if (found.size() != 1) {
    const std::string what =
        instance.empty()
            ? "one instance of plugin " + plugin
            : "one instance '" + instance + "' of plugin " + plugin;
    throw ConfigError(label + ": expected " + what + " in <extension>, found " +
                      std::to_string(found.size()));
  }
  return std::move(found.front());
}

// The blanks before position `at` back to the start of its line, when only
// blanks precede it there.
std::string LineIndent(const std::string& xml, size_t at) {
  size_t b = at;
  while (b > 0 && (xml[b - 1] == ' ' || xml[b - 1] == '\t')) --b;
  if (b > 0 && xml[b - 1] != '\n') return "";
  return xml.substr(b, at - b);
}

}  // namespace

std::map<std::string, std::string> InstanceConfig(const std::string& xml,
                                                  const std::string& plugin,
                                                  const std::string& instance,
                                                  const std::string& label) {
  const Found f = FindOne(xml, plugin, instance, label);
  std::map<std::string, std::string> out;
  for (const Tag& c : f.configs) {
    const std::string* key = c.Attribute("key");
    const std::string* value = c.Attribute("value");
    if (key) out[*key] = value ? *value : "";
  }
  return out;
}

std::string WithInstanceConfig(const std::string& xml,
                               const std::string& plugin,
                               const std::string& instance,
                               const std::map<std::string, std::string>& config,
                               const std::string& label) {
  const Found f = FindOne(xml, plugin, instance, label);
  const std::string outer = LineIndent(xml, f.open.begin);
  const std::string inner =
      f.configs.empty() ? outer + "  " : LineIndent(xml, f.configs[0].begin);
  std::string content;
  for (const auto& [key, value] : config) {
    content += "\n" + inner + "<config key=\"" + mjcf::AttributeText(key) +
               "\" value=\"" + mjcf::AttributeText(value) + "\"/>";
  }
  content += "\n" + outer;
  if (f.open.self_closing) {
    // <instance name="x"/> -> <instance name="x">...</instance>
    std::string open = xml.substr(f.open.begin, f.open.end - f.open.begin);
    size_t slash = open.rfind('/');
    open.erase(slash, 1);
    while (slash > 0 && Space(open[slash - 1])) open.erase(--slash, 1);
    return xml.substr(0, f.open.begin) + open + content + "</instance>" +
           xml.substr(f.open.end);
  }
  return xml.substr(0, f.content_begin) + content + xml.substr(f.content_end);
}

}  // namespace finwing::tunnel
