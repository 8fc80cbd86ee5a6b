// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the exceptions every stage throws instead of returning a wrong mesh.
#ifndef CGAL_SUBMAP_2_SUBMAP_ERROR_H
#define CGAL_SUBMAP_2_SUBMAP_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// Base class of all errors of the package. `exit_code()` is the CLI's exit status for it.
class Submap_error : public std::runtime_error
{
public:
  Submap_error(const std::string& what, int exit_code) : std::runtime_error(what), m_exit_code(exit_code) {}
  int exit_code() const { return m_exit_code; }
private:
  int m_exit_code;
};

/// The input is not a valid polygon (self-intersection, non-finite coordinates, ...): exit code 2.
class Invalid_input : public Submap_error
{
public:
  explicit Invalid_input(const std::string& what) : Submap_error(what, 2) {}
};

/// The input is a valid polygon that cannot be submapped with the given parameters: exit code 3.
class Not_submappable : public Submap_error
{
public:
  explicit Not_submappable(const std::string& what) : Submap_error(what, 3) {}
};

/// The run reached its time limit (`Submap_parameters::time_limit`) before any mesh it could
/// return: exit code 3. The message names the stage that was running.
class Time_limit_reached : public Not_submappable
{
public:
  explicit Time_limit_reached(const std::string& what) : Not_submappable(what) {}
};

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SUBMAP_ERROR_H
