// SPDX-License-Identifier: GPL-3.0-or-later
// submap: the files a run writes, each to a temporary file beside its target that is renamed
// over the target only when the run succeeds. Nothing that existed before the run is removed or
// changed by a failed run, and a run killed by a signal leaves no partial file.
#ifndef SUBMAP_OUTPUT_FILES_H
#define SUBMAP_OUTPUT_FILES_H

#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace submap {

// A target that cannot be written as asked: its message names the option and the path.
struct Output_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

class Output_files
{
public:
  // `input`: the file the run reads, which no output may be.
  explicit Output_files(std::string input);
  ~Output_files(); // removes the temporary files not committed
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;

  // The stream for `path`, given as option `option`, opened at once on a temporary file.
  // \throws Output_error if the path is a directory or another non-regular file, is the input,
  //         is the target of an earlier output, or its folder cannot take a new file.
  std::ofstream& add(const std::string& option, const std::string& path);
  // The temporary file of the output `option`, for a writer that takes a path (netCDF's, for
  // Exodus II) in place of the stream, which must then stay unwritten.
  const std::string& temporary_of(const std::string& option) const;
  // Flushes and renames the temporary files of the outputs whose options are in `options`
  // (all when empty) over their targets. \throws Output_error if one cannot be written.
  void commit(const std::vector<std::string>& options = {});

private:
  struct Output;
  std::string m_input;
  std::vector<std::unique_ptr<Output>> m_outputs;
};

} // namespace submap

#endif // SUBMAP_OUTPUT_FILES_H
