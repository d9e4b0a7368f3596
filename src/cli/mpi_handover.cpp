// chanfrac -> chanfrac-mpi-campaign under an MPI launch (campaign_command.hpp).
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "campaign/runner.hpp"
#include "cli/campaign_command.hpp"

namespace chanfrac::cli {

std::string mpi_campaign_executable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot locate this executable (/proc/self/exe): " + ec.message());
  return (self.parent_path() / "chanfrac-mpi-campaign").string();
}

void exec_mpi_campaign(const std::vector<std::string>& args) {
  const std::string exe = mpi_campaign_executable();
  std::vector<std::string> words{exe};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  ::execv(exe.c_str(), argv.data());
  const int err = errno;  // execv returns only on failure
  throw std::runtime_error(fmt::format(
      "launched as {} MPI ranks, but {} cannot be run ({}); it is built with CHANFRAC_WITH_MPI=ON and "
      "installed beside chanfrac. Without MPI run one process with --jobs N (or pass --no-mpi)",
      campaign::launch_world_size(), exe, std::strerror(err)));
}

}  // namespace chanfrac::cli
