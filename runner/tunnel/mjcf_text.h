// Reading and replacing the data of one <custom><text name="..." data="..."/>
// element in MJCF text, so that the tunnel can set the free stream and the
// held gait of a model it was given as a file. Plain text surgery on the one
// attribute: the rest of the file is kept byte for byte.
#pragma once

#include <map>
#include <string>

namespace finwing::tunnel {

// The data attribute of the <text> element named `name`. Throws ConfigError
// naming `label` when there is none (or more than one).
std::string CustomTextData(const std::string& xml, const std::string& name,
                           const std::string& label);

// `xml` with the data attribute of that element replaced by `data` (which
// must not contain quotes or '<').
std::string WithCustomTextData(const std::string& xml, const std::string& name,
                               const std::string& data,
                               const std::string& label);

// "k=v k=v" <-> an ordered map (a token without '=' is kept as a key with an
// empty value).
std::map<std::string, std::string> ParseData(const std::string& data);
std::string FormatData(const std::map<std::string, std::string>& pairs);

}  // namespace finwing::tunnel
