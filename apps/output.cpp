#include "flowcert/apps/output.h"

#include "flowcert/io/input_error.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>
#include <vector>

namespace flowcert::app {

namespace fs = std::filesystem;

namespace {

struct StagedFile {
  std::string target, temporary;
};

struct Outputs {
  std::vector<std::pair<std::string, std::string>> declared;  ///< (option, path) as parsed
  std::vector<StagedFile> files;
  std::vector<std::string> stdout_texts;
  std::vector<fs::path> created_directories;
};

Outputs& outputs() {
  static Outputs state;
  return state;
}

std::string directory_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string writable_directory_problem(const std::string& directory) {
  struct stat info;
  if (::stat(directory.c_str(), &info) != 0) return "the directory " + directory + " does not exist";
  if (!S_ISDIR(info.st_mode)) return directory + " is not a directory";
  if (::access(directory.c_str(), W_OK | X_OK) != 0) return "the directory " + directory + " is not writable";
  return "";
}

/// The place a path names, for "two outputs to one place" (the same file by another spelling).
std::string place_of(const std::string& path) {
  if (path == "-") return "-";
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path), error);
  return error ? path : canonical.string();
}

CLI::Option* declare(CLI::App* command, const std::string& name, std::string& path, const std::string& help,
                     std::string (*problem)(const std::string&)) {
  CLI::Option* option = command->add_option(name, path, help);
  const std::string option_name = option->get_name();
  option->check(CLI::Validator(
      [problem, option_name](std::string& value) {
        const std::string why = problem(value);
        if (why.empty()) outputs().declared.emplace_back(option_name, value);
        return why;
      },
      "", "output path"));
  return option;
}

}  // namespace

std::string output_file_problem(const std::string& path) {
  if (path == "-") return "";
  if (path.empty()) return "the output path is empty";
  struct stat info;
  if (::lstat(path.c_str(), &info) == 0) {
    if (S_ISLNK(info.st_mode)) return path + " is a symbolic link (FlowCert replaces only regular files)";
    if (S_ISDIR(info.st_mode)) return path + " is a directory";
    if (!S_ISREG(info.st_mode)) return path + " is not a regular file (a FIFO, device or socket; FlowCert replaces only regular files)";
    if (::access(path.c_str(), W_OK) != 0) return path + " is not writable";
  }
  return writable_directory_problem(directory_of(path));
}

std::string output_directory_problem(const std::string& path) {
  if (path.empty()) return "the output directory is empty";
  if (path == "-") return "'-' is not a directory";
  struct stat info;
  if (::stat(path.c_str(), &info) == 0) return writable_directory_problem(path);
  // a new folder: the nearest existing ancestor must be a writable directory
  fs::path ancestor = fs::absolute(path).parent_path();
  while (!ancestor.empty() && ::stat(ancestor.c_str(), &info) != 0 && ancestor != ancestor.root_path())
    ancestor = ancestor.parent_path();
  return writable_directory_problem(ancestor.empty() ? std::string(".") : ancestor.string());
}

CLI::Option* add_output_option(CLI::App* command, const std::string& name, std::string& path,
                               const std::string& help) {
  return declare(command, name, path, help, output_file_problem);
}

CLI::Option* add_output_directory_option(CLI::App* command, const std::string& name, std::string& path,
                                         const std::string& help) {
  return declare(command, name, path, help, output_directory_problem);
}

void check_distinct_outputs() {
  const auto& declared = outputs().declared;
  for (std::size_t i = 0; i < declared.size(); ++i)
    for (std::size_t j = i + 1; j < declared.size(); ++j)
      if (place_of(declared[i].second) == place_of(declared[j].second))
        throw InputError(declared[i].first + " and " + declared[j].first + " both write to " +
                         (declared[i].second == "-" ? std::string("stdout ('-')") : declared[j].second) +
                         ": give each output its own place");
}

void prepare_output_directory(const std::string& path) {
  std::vector<fs::path> missing;
  for (fs::path p = fs::absolute(path); !p.empty() && !fs::exists(p); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.root_path()) break;
  }
  std::error_code error;
  fs::create_directories(path, error);
  if (error || !fs::is_directory(path)) throw InputError(path + ": cannot create the directory");
  for (const fs::path& p : missing) outputs().created_directories.push_back(p);
}

void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path == "-") {
    std::ostringstream text;
    write(text);
    outputs().stdout_texts.push_back(text.str());
    return;
  }
  const std::string why = output_file_problem(path);
  if (!why.empty()) throw InputError("cannot write " + path + ": " + why);
  // A temporary beside the target (same file system: the rename is atomic).
  std::string pattern = (fs::path(directory_of(path)) / ("." + fs::path(path).filename().string() + ".XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int descriptor = ::mkstemp(name.data());
  if (descriptor < 0) throw InputError("cannot write " + path + ": " + std::strerror(errno));
  ::close(descriptor);
  const std::string temporary(name.data());
  outputs().files.push_back({path, temporary});
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (out) write(out);
  out.flush();
  if (!out) throw InputError("error while writing " + path + " (disk full?)");
}

void commit_outputs() {
  Outputs& state = outputs();
  const mode_t mask = ::umask(0);
  ::umask(mask);
  for (const StagedFile& f : state.files) {
    // mkstemp made the temporary 0600: a replaced file keeps its mode, a new one gets the usual
    struct stat existing;
    ::chmod(f.temporary.c_str(), ::stat(f.target.c_str(), &existing) == 0 ? existing.st_mode & 07777 : 0666 & ~mask);
    if (std::rename(f.temporary.c_str(), f.target.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      discard_outputs();
      throw InputError("cannot move the output into place at " + f.target + ": " + why);
    }
  }
  state.files.clear();
  state.created_directories.clear();
  for (const std::string& text : state.stdout_texts) std::cout << text;
  std::cout.flush();
  state.stdout_texts.clear();
}

void discard_outputs() {
  Outputs& state = outputs();
  for (const StagedFile& f : state.files) std::remove(f.temporary.c_str());
  state.files.clear();
  state.stdout_texts.clear();
  std::error_code error;
  for (const fs::path& p : state.created_directories) fs::remove(p, error);  // only if empty
  state.created_directories.clear();
}

}  // namespace flowcert::app
