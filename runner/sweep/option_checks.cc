#include "runner/sweep/option_checks.h"

#include <algorithm>
#include <thread>

#include "runner/output/validators.h"

namespace finwing::sweep {
namespace {

// The value CLI11 assigns to a T option from `text` (false: none).
template <typename T>
bool Assigned(const std::string& text, T& value) {
  return CLI::detail::lexical_assign<T, T>(text, value);
}

template <typename T>
CLI::Validator ValueCheck(std::function<bool(T)> ok,
                          std::function<std::string(T)> message) {
  return output::TextCheck(
      [ok = std::move(ok)](const std::string& text) {
        T value{};
        return !Assigned(text, value) || ok(value);
      },
      [message = std::move(message)](const std::string& text) {
        T value{};
        Assigned(text, value);
        return message(value);
      });
}

}  // namespace

CLI::Validator WholeNumberInRange(const std::string& option, int lo, int hi) {
  return ValueCheck<int>(
      [lo, hi](int v) { return v >= lo && v <= hi; },
      [option, lo, hi](int v) {
        return option + ": expected a whole number in [" + std::to_string(lo) +
               ", " + std::to_string(hi) + "], got " + std::to_string(v);
      });
}

CLI::Validator RealNumberCheck(std::function<bool(double)> ok,
                               const std::string& message) {
  return RealNumberCheck(std::move(ok), [message](double) { return message; });
}

CLI::Validator RealNumberCheck(std::function<bool(double)> ok,
                               std::function<std::string(double)> message) {
  return ValueCheck<double>(std::move(ok), std::move(message));
}

CLI::Validator ThreadsCheck() {
  return ValueCheck<int>([](int v) { return v >= 0; },
                         [](int v) {
                           return "--threads: expected a whole number >= 1 "
                                  "(0: all cores), got " +
                                  std::to_string(v);
                         });
}

int WorkerThreads(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace finwing::sweep
