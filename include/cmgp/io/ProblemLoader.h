#pragma once

/// \file
/// \brief Loading and validating `cmgp-problem/1` YAML files.

#include <string>

#include "cmgp/domain/Problem.h"

namespace cmgp {

/// \name The range of numbers a problem can represent
/// The loader rejects a file whose numbers, or the quantities derived from them, lie outside these
/// ranges (problem-format.md: every number and derived quantity finite, counts the program can hold).
/// @{

/// The largest magnitude of a coordinate: every polygon vertex (box corners included), box
/// centre, centre of mass, pose component, bound and workspace corner [m, or rad for angles]. A
/// double near 1e6 resolves 1.2e-10, finer than the finest plan tolerance (1e-9, "unchanged pose"),
/// so every tolerance the plan rules apply is resolvable anywhere in the world, and squared
/// extents stay far from overflow (FCL's broad phase squares them: a box of size 1e308 crashed it,
/// and one of 1e16 lost every contact to rounding).
inline constexpr double kMaxProblemCoordinate = 1e6;

/// The smallest side of a box and the smallest extent (bounding-box diagonal) of a polygon
/// [m]. The plan tolerances scale with the object (eps_slip = L / 1000), so an object of this size
/// keeps eps_slip = 1e-9 m, still about ten roundings of a coordinate at kMaxProblemCoordinate.
inline constexpr double kMinProblemLength = 1e-6;

/// The range [kMinProblemScale, kMaxProblemScale] of every physical scale, in SI units: the
/// mass [kg], the components and norm of gravity [m/s^2], the support's max_force [N] and
/// max_torque [N m], max_normal_force [N], friction coefficients (which may also be 0), and the
/// force scale derived from them (the weight m |g|, or the planar support's f_max) [N]. Products of
/// a few such scales and lengths (torques, the limit surface's (m_max / f_max)^2, the planner's
/// scaled wrenches) stay within about 1e+-60, far inside a double's 1e+-308, so every derived
/// quantity is finite and non-zero; no manipulation problem comes near either end.
inline constexpr double kMinProblemScale = 1e-12;
/// The upper end of the range of physical scales (see kMinProblemScale).
inline constexpr double kMaxProblemScale = 1e12;

/// The most fingers a problem may have (`fingers.count`). Every finger adds a contact to
/// each state and a force block to each quasi-static solve; a billion made the planner allocate
/// without bound, and a hand with more than 100 point fingers is not a manipulation problem.
inline constexpr int kMaxFingerCount = 100;

/// @}

/// Options of the loader that come from the planner rather than the file.
struct ProblemLoadOptions {
    /// The start pose may penetrate the environment by at most this much [m].
    double maxPenetration{1e-3};
};

/// \brief Loads and validates a `cmgp-problem/1` YAML file, enforcing every rule of the problem
/// format, and derives its quantities; sourcePath = path.
/// @throws cmgp::Exception with the message "<file>: <field path>: <what is wrong>", e.g.
///         "p.yaml: environment[2].polygon: polygon is clockwise; list its vertices counter-clockwise",
///         or "<file>: cannot read: <reason>" (also for a file larger than the input limit, see
///         readInputFile()); also if options.maxPenetration is negative or not finite
Problem loadProblem(const std::string& path, const ProblemLoadOptions& options = {});

/// \brief Parses and validates one YAML document exactly as loadProblem(); `sourceName` stands for
/// the file in messages and becomes sourcePath.
/// @throws cmgp::Exception "<sourceName>: <field path>: <what is wrong>" for any broken rule or YAML
///         syntax error, for a recursive YAML alias and for aliases that expand the document
///         beyond 4 nodes per byte of text plus 10^6; also if options.maxPenetration is negative
///         or not finite
Problem parseProblem(const std::string& yamlText, const std::string& sourceName,
                     const ProblemLoadOptions& options = {});

}  // namespace cmgp
