// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the exceptions every stage throws instead of returning a wrong mesh.
#ifndef CGAL_SUBMAP_2_SUBMAP_ERROR_H
#define CGAL_SUBMAP_2_SUBMAP_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// What kind of error a `Submap_error` is, as `Surface_mesh_parameterization`'s `Error_code`.
/// The library says what went wrong; what a program makes of it (the CLI's exit status) is the
/// program's business.
enum class Error_code {
  INVALID_INPUT,     ///< the face or the parameters are not valid
  NOT_SUBMAPPABLE,   ///< a valid face that cannot be submapped with these parameters
  TIME_LIMIT_REACHED, ///< the time limit came before any mesh could be returned
  CANCELLED           ///< the `progress` callback asked the run to stop
};

/// \ingroup PkgSubmap2Ref
/// Base class of all errors of the package; `code()` says which kind it is.
class Submap_error : public std::runtime_error
{
public:
  /// An error of kind `code`, whose `what()` is the message `what`.
  Submap_error(const std::string& what, Error_code code) : std::runtime_error(what), m_code(code) {}
  /// The kind of error.
  Error_code code() const { return m_code; }
private:
  Error_code m_code;
};

/// \ingroup PkgSubmap2Ref
/// The input is not a valid polygon (self-intersection, non-finite coordinates, ...).
class Invalid_input : public Submap_error
{
public:
  /// The message names what is wrong and where.
  explicit Invalid_input(const std::string& what) : Submap_error(what, Error_code::INVALID_INPUT) {}
};

/// \ingroup PkgSubmap2Ref
/// The input is a valid polygon that cannot be submapped with the given parameters.
class Not_submappable : public Submap_error
{
public:
  /// The message names the stage and the reason; `code` is `NOT_SUBMAPPABLE` but for the
  /// derived `Time_limit_reached`.
  explicit Not_submappable(const std::string& what, Error_code code = Error_code::NOT_SUBMAPPABLE)
    : Submap_error(what, code) {}
};

/// \ingroup PkgSubmap2Ref
/// The run reached its time limit (the `time_limit` named parameter) before any mesh it could
/// return. The message names the stage that was running.
class Time_limit_reached : public Not_submappable
{
public:
  /// The message names the stage that was running.
  explicit Time_limit_reached(const std::string& what, Error_code code = Error_code::TIME_LIMIT_REACHED) : Not_submappable(what, code) {}
};

/// \ingroup PkgSubmap2Ref
/// The `progress` callback returned false: the run stopped at the next point it reports from,
/// as it stops at its time limit (a `Time_limit_reached` whose `code()` is `CANCELLED`). The
/// message names the stage that was running.
class Cancelled : public Time_limit_reached
{
public:
  /// The message names the stage that was running.
  explicit Cancelled(const std::string& what) : Time_limit_reached(what, Error_code::CANCELLED) {}
};

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_SUBMAP_ERROR_H
