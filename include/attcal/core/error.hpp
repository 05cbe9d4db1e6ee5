// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The one exception attcal throws: bad user input (a survey file, a data file, an argument).
/// Numerical outcomes of estimation are values (see each estimator's result), never exceptions;
/// broken invariants are programmer errors and use assert.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace attcal {

/// Bad input that stops the work at hand. what() reads "file:line: message" (line omitted when
/// 0, file omitted when empty), the form the CLI prints and editors jump to.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, const std::string& message);
  explicit InputError(const std::string& message) : InputError({}, 0, message) {}

  const std::string& file() const { return file_; }
  /// 1-based line number in file(); 0 when the error is about the file as a whole.
  std::size_t line() const { return line_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string message_;
};

}  // namespace attcal
