// SPDX-License-Identifier: MIT
#include "data_dir.hpp"

namespace attcal::cli {

std::filesystem::path data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (ec ? std::filesystem::path(".") : exe.parent_path()) / ".." / "share" / "attcal";
}

}  // namespace attcal::cli
