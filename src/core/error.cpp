// SPDX-License-Identifier: MIT
#include "attcal/core/error.hpp"

#include <utility>

namespace attcal {
namespace {

std::string located(const std::string& file, std::size_t line, const std::string& message) {
  std::string out;
  if (!file.empty()) {
    out.append(file);
    if (line > 0) out.append(":").append(std::to_string(line));
    out.append(": ");
  }
  out.append(message);
  return out;
}

}  // namespace

InputError::InputError(std::string file, std::size_t line, const std::string& message)
    : std::runtime_error(located(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

}  // namespace attcal
