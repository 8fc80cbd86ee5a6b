// SPDX-License-Identifier: GPL-3.0-or-later
#include "output_files.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace submap {
namespace {

// The temporary files of the run, for the signal handler: fixed storage, since a handler may
// only call async-signal-safe functions (unlink, signal, raise).
constexpr std::size_t max_temporaries = 16;
std::array<char[4096], max_temporaries> temporary_path;
volatile std::sig_atomic_t temporary_used[max_temporaries];

extern "C" void remove_temporaries_and_die(int signal)
{
  for(std::size_t i = 0; i < max_temporaries; ++i)
    if(temporary_used[i]) ::unlink(temporary_path[i]);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

constexpr int handled_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXCPU, SIGXFSZ};

void install_handlers()
{
  static bool installed = false;
  if(installed) return;
  installed = true;
  for(int s : handled_signals) std::signal(s, remove_temporaries_and_die);
}

// Holds the handled signals back while a temporary file exists but is not yet in the table, so
// that a signal in between cannot leave it behind; they arrive when the scope ends.
class Signals_held
{
public:
  Signals_held()
  {
    sigset_t held;
    sigemptyset(&held);
    for(int s : handled_signals) sigaddset(&held, s);
    ::sigprocmask(SIG_BLOCK, &held, &m_previous);
  }
  ~Signals_held() { ::sigprocmask(SIG_SETMASK, &m_previous, nullptr); }
  Signals_held(const Signals_held&) = delete;
  Signals_held& operator=(const Signals_held&) = delete;

private:
  sigset_t m_previous;
};

std::string in_quotes(const std::string& path) { return "'" + path + "'"; }

} // namespace

struct Output_files::Output
{
  std::string option, path, target, temporary;
  std::ofstream stream;
  std::size_t slot = max_temporaries;
  bool committed = false;
};

Output_files::Output_files(std::string input) : m_input(std::move(input)) { install_handlers(); }

Output_files::~Output_files()
{
  for(const auto& o : m_outputs) {
    if(o->committed) continue;
    o->stream.close();
    if(!o->temporary.empty()) ::unlink(o->temporary.c_str());
    if(o->slot < max_temporaries) temporary_used[o->slot] = 0;
  }
}

std::ofstream& Output_files::add(const std::string& option, const std::string& path)
{
  namespace fs = std::filesystem;
  const std::string where = option + " " + in_quotes(path);
  if(path.empty()) throw Output_error(option + ": the path is empty");
  // The target as it will be replaced: through symbolic links, so that a link keeps pointing at
  // the new file and aliasing is seen through it.
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if(ec) throw Output_error("cannot write " + in_quotes(path) + ": " + ec.message());
  struct stat info;
  const bool exists = ::stat(target.c_str(), &info) == 0;
  if(exists && S_ISDIR(info.st_mode)) throw Output_error(where + " is a directory");
  if(exists && !S_ISREG(info.st_mode))
    throw Output_error(where + " is not a regular file (outputs are written beside it and renamed over it)");
  struct stat input;
  if(exists && ::stat(m_input.c_str(), &input) == 0 && input.st_dev == info.st_dev && input.st_ino == info.st_ino)
    throw Output_error(where + " is the input file");
  if(!exists && fs::weakly_canonical(fs::absolute(m_input, ec), ec) == target)
    throw Output_error(where + " is the input file");
  for(const auto& o : m_outputs)
    if(o->target == target.string())
      throw Output_error(where + " is also the target of " + o->option + " " + in_quotes(o->path));

  auto o = std::make_unique<Output>();
  o->option = option;
  o->path = path;
  o->target = target.string();
  std::string name = (target.parent_path() / ("." + target.filename().string() + ".submap-XXXXXX")).string();
  const Signals_held held;
  const int fd = ::mkstemp(name.data());
  if(fd < 0) throw Output_error("cannot write " + in_quotes(path) + ": " + std::strerror(errno));
  o->temporary = name;
  // The mode a new file would get (or the target's own), not mkstemp's 0600.
  mode_t mode = exists ? (info.st_mode & 07777) : 0;
  if(!exists) { const mode_t mask = ::umask(0); ::umask(mask); mode = 0666 & ~mask; }
  ::fchmod(fd, mode);
  ::close(fd);
  for(std::size_t i = 0; i < max_temporaries; ++i)
    if(!temporary_used[i] && name.size() < sizeof(temporary_path[i])) {
      std::memcpy(temporary_path[i], name.c_str(), name.size() + 1);
      std::atomic_signal_fence(std::memory_order_seq_cst); // the path is whole before a handler sees it used
      temporary_used[i] = 1;
      o->slot = i;
      break;
    }
  o->stream.open(name, std::ios::binary | std::ios::trunc);
  if(!o->stream) throw Output_error("cannot write " + in_quotes(path) + ": " + std::strerror(errno));
  m_outputs.push_back(std::move(o));
  return m_outputs.back()->stream;
}

const std::string& Output_files::temporary_of(const std::string& option) const
{
  for(const auto& o : m_outputs)
    if(o->option == option) return o->temporary;
  throw Output_error(option + ": no such output");
}

void Output_files::commit(const std::vector<std::string>& options)
{
  for(const auto& o : m_outputs) {
    if(o->committed || (!options.empty() && std::find(options.begin(), options.end(), o->option) == options.end()))
      continue;
    o->stream.flush();
    const bool written = static_cast<bool>(o->stream);
    o->stream.close();
    if(!written || o->stream.fail()) throw Output_error("cannot write " + in_quotes(o->path) + ": " + std::strerror(errno));
    if(std::rename(o->temporary.c_str(), o->target.c_str()) != 0)
      throw Output_error("cannot write " + in_quotes(o->path) + ": " + std::strerror(errno));
    o->committed = true;
    if(o->slot < max_temporaries) temporary_used[o->slot] = 0;
  }
}

} // namespace submap
