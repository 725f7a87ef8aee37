// Files a run appends rows to as it goes (diagnostics/*.csv): fresh, or resumed by a restart.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace undex {

/// Opens `file` for the rows of a run. Fresh, it is truncated and gets `header`; resumed
/// (a run restarted from a checkpoint) it is appended to, and gets the header only when
/// it is missing or empty.
inline void openRowFile(std::ofstream& out, const std::filesystem::path& file, std::string_view header, bool resume) {
  std::error_code ec;
  const bool empty = !resume || !std::filesystem::exists(file, ec) || std::filesystem::file_size(file, ec) == 0;
  out.open(file, resume ? std::ios::out | std::ios::app : std::ios::out | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  if (empty) out << header;
}

/// Cuts `file` back to `size` bytes when it is longer: drops the rows a killed run wrote
/// after its last checkpoint. A missing or shorter file is left alone.
inline void truncateRowFile(const std::filesystem::path& file, std::uintmax_t size) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec) && std::filesystem::file_size(file) > size)
    std::filesystem::resize_file(file, size);
}

}  // namespace undex
