// `finwing validate`: models loaded one after the other, each described by
// its sizes, time step, integrator and its plugin instances' resolved
// parameters.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace finwing::run {

// Loads each file in turn and prints its description to `report`, so that
// the models before a bad one are reported. Throws ConfigError naming the
// file, the instance and the key of the first bad model.
void DescribeModels(const std::vector<std::string>& files,
                    std::ostream& report);

}  // namespace finwing::run
