#include "io/output_dir.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <iterator>
#include <map>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "core/error.hpp"
#include "io/json_tree.hpp"
#include "io/row_file.hpp"
#include "io/toml_nesting.hpp"

namespace undex {

namespace fs = std::filesystem;

namespace {

constexpr std::array<std::string_view, 4> kTopFiles{"case.toml", "undex.log", "summary.json", "checkpoint.h5"};
constexpr std::array<std::string_view, 3> kSnapshotLists{"index.csv", "snapshots.pvd", "snapshots_3d.pvd"};
constexpr std::array<std::string_view, 6> kDiagnostics{"front.csv",    "detonation.csv", "interface.csv",
                                                       "mixing.csv",   "envelope.csv",   "gauges.csv"};
/// The folders a run writes into, besides the directory itself.
constexpr std::array<std::string_view, 2> kFolders{"snapshots", "diagnostics"};

template <std::size_t N>
bool isOneOf(std::string_view name, const std::array<std::string_view, N>& names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// NNNN.csv, NNNN.vtu or NNNN_3d.vtu, with four digits or more.
bool isSnapshotName(std::string_view name) {
  std::size_t digits = 0;
  while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) ++digits;
  if (digits < 4) return false;
  const std::string_view rest = name.substr(digits);
  return rest == ".csv" || rest == ".vtu" || rest == "_3d.vtu";
}

/// gauge_<name>.csv or probe_<name>.csv.
bool isPointSeriesName(std::string_view name) {
  for (const std::string_view prefix : {"gauge_", "probe_"})
    if (name.starts_with(prefix) && name.ends_with(".csv") && name.size() > prefix.size() + 4) return true;
  return false;
}

/// `name` in the case.toml of `dir`; empty without a readable one.
std::string caseNameIn(const fs::path& dir) {
  try {
    std::ifstream in(dir / "case.toml", std::ios::binary);
    if (!in) return {};
    const std::string text(std::istreambuf_iterator<char>(in), {});
    if (tomlNesting(text).depth > kMaxTomlDepth) return {};  // toml++ would run out of stack
    const toml::table t = toml::parse(text);  // no source path: see readCase
    return t["name"].value_or(std::string());
  } catch (const std::bad_alloc&) {  // memory, not a case.toml that cannot be read
    throw;
  } catch (const std::exception&) {
    return {};
  }
}

/// `status` in the summary.json of `dir`; empty without a readable one.
std::string statusIn(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return {};
  const JsonTree summary(nlohmann::json::parse(in, nullptr, false));
  const nlohmann::json& j = summary.value;
  return j.is_object() && j.contains("status") && j["status"].is_string() ? j["status"].get<std::string>()
                                                                          : std::string();
}

}  // namespace

bool isRunFile(const fs::path& relative) {
  std::string name = relative.filename().string();
  if (name.ends_with(".tmp")) name.resize(name.size() - 4);
  const fs::path folder = relative.parent_path();
  if (folder.empty()) return isOneOf(name, kTopFiles);
  if (folder == "snapshots") return isOneOf(name, kSnapshotLists) || isSnapshotName(name);
  if (folder == "diagnostics") return isOneOf(name, kDiagnostics) || isPointSeriesName(name);
  return false;
}

RunFiles runFilesIn(const fs::path& dir) {
  RunFiles r;
  r.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return r;
  auto scan = [&](const fs::path& folder) {
    if (!fs::is_directory(dir / folder, ec)) return;
    for (const auto& e : fs::directory_iterator(dir / folder)) {
      const fs::path relative = folder / e.path().filename();
      if (!e.is_directory(ec) && isRunFile(relative)) r.files.push_back(relative);
    }
  };
  scan({});
  for (const std::string_view folder : kFolders) scan(fs::path(folder));
  std::sort(r.files.begin(), r.files.end());
  if (!r.files.empty()) {
    r.caseName = caseNameIn(dir);
    r.status = statusIn(dir);
  }
  return r;
}

std::string describe(const RunFiles& r) {
  std::vector<std::string> parts;
  std::map<std::string, std::size_t> perFolder;
  for (const fs::path& f : r.files) {
    if (f.parent_path().empty()) parts.push_back(f.string());
    else ++perFolder[f.parent_path().string()];
  }
  for (const std::string_view folder : kFolders)
    if (const auto it = perFolder.find(std::string(folder)); it != perFolder.end())
      parts.push_back(fmt::format("{} file{} in {}/", it->second, it->second == 1 ? "" : "s", folder));
  const std::string what = r.caseName.empty() ? std::string("a run of a case no case.toml names")
                                              : fmt::format("a run of case '{}'", r.caseName);
  return fmt::format("{} ({}{})", what, r.status.empty() ? std::string() : r.status + "; ",
                     fmt::join(parts, ", "));
}

RunFiles claimOutputDir(const fs::path& dir, const std::string& caseName, bool overwrite) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputDirError(fmt::format("output directory {} is not a directory: give another one with -o", dir.string()));
  RunFiles r = runFilesIn(dir);
  const bool onlyTemporaries =
      std::all_of(r.files.begin(), r.files.end(), [](const fs::path& f) { return f.extension() == ".tmp"; });
  if (onlyTemporaries || overwrite || (!r.caseName.empty() && r.caseName == caseName)) return r;
  throw OutputDirError(fmt::format(
      "output directory {} holds {}; this run is of case '{}'. Give another directory with -o, or --overwrite to "
      "delete that run's files (other files there stay)",
      dir.string(), describe(r), caseName));
}

void removeRunFiles(const RunFiles& r) {
  for (const fs::path& f : r.files) fs::remove(r.dir / f);
  std::error_code ec;
  for (const std::string_view folder : kFolders)
    if (fs::is_directory(r.dir / folder, ec) && fs::is_empty(r.dir / folder, ec)) fs::remove(r.dir / folder, ec);
}

std::vector<fs::path> removeStrayTemporaries(const fs::path& dir) {
  std::vector<fs::path> removed;
  for (const fs::path& f : runFilesIn(dir).files)
    if (f.extension() == ".tmp" && fs::remove(dir / f)) removed.push_back(f);
  return removed;
}

std::vector<fs::path> copyRunFiles(const fs::path& from, const fs::path& to, const std::vector<fs::path>& whole,
                                   const std::vector<std::pair<std::string, std::uint64_t>>& cut) {
  std::vector<fs::path> missing;
  auto copy = [&](const fs::path& relative) {
    std::error_code ec;
    if (!fs::is_regular_file(from / relative, ec)) {
      missing.push_back(relative);
      return false;
    }
    fs::create_directories((to / relative).parent_path());
    fs::copy_file(from / relative, to / relative, fs::copy_options::overwrite_existing);
    return true;
  };
  for (const fs::path& f : whole) copy(f);
  for (const auto& [f, bytes] : cut)
    if (copy(f)) truncateRowFile(to / f, bytes);
  return missing;
}

}  // namespace undex
