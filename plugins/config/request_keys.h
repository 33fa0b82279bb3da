// The keys of a request: the settings that a command of the `finwing`
// program and its Python function take, declared once with their kind,
// unit, range, default and meaning. The command line's options, Python's
// keyword arguments and the key tables of docs/ come from that declaration,
// and every request is read and checked through it: the program and Python
// refuse the same values with the same words ("tunnel: key 'periods':
// expected a whole number in [1, 1000], got 0").
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing {

enum class KeyKind { kNumber, kWhole, kText, kChoice, kFlag };

struct KeyDecl {
  std::string name;  // as users write it: a TOML key, a Python keyword
  KeyKind kind = KeyKind::kNumber;
  std::string unit;  // SI unit of a number; empty: none
  Range range;       // a number's or a whole number's
  std::vector<std::string> choices;
  std::string help;      // one line, with its equation or table
  std::string fallback;  // the default as text (empty: none, or `unset`)
  std::string unset;     // what an absent optional number means
  std::string form;      // a text's form, e.g. "K/N"
  size_t count = 1;      // numbers in a list; 0: any number, 1: one number
  bool required = false;
  bool positional = false;  // the program's argument rather than an option

  // The program's option: "--" and the name with '-' for '_'; "--no-" for
  // a flag that is on by default.
  std::string Option() const;
  // "a whole number in [1, 1000]", "one of {rk4, euler}", ...
  std::string Expected() const;
  // The help line of the program's option and of the docs.
  std::string HelpLine() const;
};

// The key table of a list of keys, for docs/ (Markdown).
std::string KeysMarkdown(const std::vector<KeyDecl>& keys);

// The keys of the request struct `Request`: each bound to the field it
// sets. A request's defaults are those of `Request{}`.
template <class Request>
class RequestKeys {
 public:
  template <class T>
  using Field = std::function<T&(Request&)>;

  explicit RequestKeys(std::string request) : request_(std::move(request)) {}

  const std::string& request() const { return request_; }
  const std::vector<KeyDecl>& decls() const { return decls_; }
  // The declaration of one key, for readers of other formats (TOML) that
  // take the same key; throws std::out_of_range for an undeclared name.
  const KeyDecl& Key(const std::string& name) const {
    for (const auto& d : decls_) {
      if (d.name == name) return d;
    }
    throw std::out_of_range{request_ + ": no key '" + name + "'"};
  }

  RequestKeys& Number(std::string name, Field<double> field, std::string unit,
                      const Range& range, std::string help) {
    KeyDecl d = Decl(std::move(name), KeyKind::kNumber, std::move(help));
    d.unit = std::move(unit);
    d.range = range;
    return Add(
        d,
        [field, d](Request& r, Config& c) {
          field(r) = c.Number(d.name, field(r), d.range, d.unit);
        },
        [field](Request& r) { return NumberText(field(r)); });
  }

  // An optional number: absent means `unset` (for example "the time-step
  // policy").
  RequestKeys& OptionalNumber(std::string name,
                              Field<std::optional<double>> field,
                              std::string unit, const Range& range,
                              std::string help, std::string unset) {
    KeyDecl d = Decl(std::move(name), KeyKind::kNumber, std::move(help));
    d.unit = std::move(unit);
    d.range = range;
    d.unset = std::move(unset);
    return Add(
        d,
        [field, d](Request& r, Config& c) {
          if (c.Has(d.name)) {
            field(r) = c.Number(d.name, 0.0, d.range, d.unit);
          }
        },
        [field](Request& r) -> std::optional<std::string> {
          if (!field(r)) return std::nullopt;
          return NumberText(*field(r));
        });
  }

  // A comma list of numbers; `count` > 0 takes exactly that many (one value
  // is repeated), 0 any number but none. An empty list is absent.
  RequestKeys& NumberList(std::string name, Field<std::vector<double>> field,
                          size_t count, std::string unit, const Range& range,
                          std::string help) {
    KeyDecl d = Decl(std::move(name), KeyKind::kNumber, std::move(help));
    d.unit = std::move(unit);
    d.range = range;
    d.count = count;
    return Add(
        d,
        [field, d](Request& r, Config& c) {
          field(r) = c.NumberList(d.name, field(r), d.count, d.range, d.unit);
        },
        [field](Request& r) -> std::optional<std::string> {
          if (field(r).empty()) return std::nullopt;
          std::string text;
          for (double v : field(r)) {
            text += (text.empty() ? "" : ",") + NumberText(v);
          }
          return text;
        });
  }

  RequestKeys& Whole(std::string name, Field<int> field, int lo, int hi,
                     std::string help) {
    KeyDecl d = Decl(std::move(name), KeyKind::kWhole, std::move(help));
    d.range = Range::Closed(lo, hi);
    return Add(
        d,
        [field, d](Request& r, Config& c) {
          field(r) = static_cast<int>(
              c.WholeNumber(d.name, field(r), static_cast<long>(d.range.lo),
                            static_cast<long>(d.range.hi)));
        },
        [field](Request& r) { return std::to_string(field(r)); });
  }

  // Text; `required` refuses an absent or empty value.
  RequestKeys& Text(std::string name, Field<std::string> field,
                    std::string help, bool required = false,
                    bool positional = false) {
    KeyDecl d = Decl(std::move(name), KeyKind::kText, std::move(help));
    d.required = required;
    d.positional = positional;
    return Add(
        d,
        [field, d](Request& r, Config& c) {
          field(r) = c.String(d.name, field(r));
          if (d.required && field(r).empty()) {
            throw ConfigError(c.KeyMessage(d.name, "required: " + d.help));
          }
        },
        [field](Request& r) { return field(r); });
  }

  // One of `choices`; the default must be one of them.
  RequestKeys& Choice(std::string name, Field<std::string> field,
                      std::vector<std::string> choices, std::string help) {
    KeyDecl d = Decl(std::move(name), KeyKind::kChoice, std::move(help));
    d.choices = std::move(choices);
    return Add(
        d,
        [field, d](Request& r, Config& c) {
          field(r) = c.Choice(d.name, field(r), d.choices);
        },
        [field](Request& r) { return field(r); });
  }

  // One of the named values of `E`; absent means `unset` (for example "the
  // model's").
  template <class E>
  RequestKeys& OptionalChoice(std::string name, Field<std::optional<E>> field,
                              std::vector<std::pair<std::string, E>> values,
                              std::string help, std::string unset) {
    KeyDecl d = Decl(std::move(name), KeyKind::kChoice, std::move(help));
    for (const auto& [text, value] : values) d.choices.push_back(text);
    d.unset = std::move(unset);
    return Add(
        d,
        [field, d, values](Request& r, Config& c) {
          if (!c.Has(d.name)) return;
          const std::string text = c.Choice(d.name, "", d.choices);
          for (const auto& [name, value] : values) {
            if (name == text) field(r) = value;
          }
        },
        [field, values](Request& r) -> std::optional<std::string> {
          if (!field(r)) return std::nullopt;
          for (const auto& [name, value] : values) {
            if (value == *field(r)) return name;
          }
          return std::nullopt;
        });
  }

  // A value of its own text form: `parse(text, where)` reads it (throwing
  // ConfigError naming `where`), `show` gives its text (nullopt: the
  // default, left out), `expected` names the form in docs.
  template <class T>
  RequestKeys& Parsed(
      std::string name, Field<T> field,
      std::function<T(const std::string&, const std::string&)> parse,
      std::function<std::optional<std::string>(const T&)> show,
      std::string expected, std::string help) {
    KeyDecl d = Decl(std::move(name), KeyKind::kText, std::move(help));
    d.form = std::move(expected);
    return Add(
        d,
        [field, d, parse](Request& r, Config& c) {
          if (c.Has(d.name)) {
            field(r) = parse(c.String(d.name, ""),
                             c.where() + ": key '" + d.name + "'");
          }
        },
        [field, show](Request& r) { return show(field(r)); });
  }

  // The keys of a part of the request (a struct inside it), read into that
  // part; their defaults are those of the whole request's.
  template <class Part>
  RequestKeys& Include(const RequestKeys<Part>& part,
                       std::type_identity_t<Field<Part>> field) {
    for (const auto& key : part.keys_) {
      Add(
          key.decl,
          [field, read = key.read](Request& r, Config& c) {
            read(field(r), c);
          },
          [field, show = key.show](Request& r) { return show(field(r)); });
    }
    return *this;
  }

  // On or off: true/false (the program's option takes no value).
  RequestKeys& Flag(std::string name, Field<bool> field, std::string help) {
    KeyDecl d = Decl(std::move(name), KeyKind::kFlag, std::move(help));
    return Add(
        d,
        [field, d](Request& r, Config& c) {
          field(r) = c.Bool(d.name, field(r));
        },
        [field](Request& r) {
          return std::string(field(r) ? "true" : "false");
        });
  }

  // Sets `request`'s fields from `values` (key -> text), each read and
  // checked as declared. Throws ConfigError "REQUEST: key 'K': ..." for a
  // bad value, an unknown key or a missing required one.
  void Read(const std::map<std::string, std::string>& values,
            Request* request) const {
    Config config(request_, values);
    for (const auto& key : keys_) key.read(*request, config);
    config.Finish(Names());
  }

  // Checks the values that `request` holds, set in code, as Read checks
  // text: the same ranges and the same messages.
  void Check(const Request& request) const {
    Request scratch = request;
    Read(Values(request), &scratch);
  }

  // The text of each key that `request` sets.
  std::map<std::string, std::string> Values(const Request& request) const {
    Request copy = request;
    std::map<std::string, std::string> values;
    for (const auto& key : keys_) {
      if (auto text = key.show(copy)) values[key.decl.name] = *text;
    }
    return values;
  }

 private:
  using Reader = std::function<void(Request&, Config&)>;
  using Shower = std::function<std::optional<std::string>(Request&)>;
  struct Entry {
    KeyDecl decl;
    Reader read;
    Shower show;
  };

  static KeyDecl Decl(std::string name, KeyKind kind, std::string help) {
    KeyDecl d;
    d.name = std::move(name);
    d.kind = kind;
    d.help = std::move(help);
    return d;
  }
  static std::string NumberText(double v) { return FormatNumber(v); }

  RequestKeys& Add(KeyDecl decl, Reader read, Shower show) {
    Request defaults{};
    decl.fallback = show(defaults).value_or("");
    decls_.push_back(decl);
    keys_.push_back({std::move(decl), std::move(read), std::move(show)});
    return *this;
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& d : decls_) names.push_back(d.name);
    return names;
  }

  template <class>
  friend class RequestKeys;

  std::string request_;
  std::vector<KeyDecl> decls_;
  std::vector<Entry> keys_;
};

}  // namespace finwing
