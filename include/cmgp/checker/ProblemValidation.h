#pragma once

/// \file
/// \brief The rules of the `cmgp-problem/1` format (docs/problem-format.md): a ProblemDescription
/// checked against every rule and turned into a Problem with its derived quantities. No YAML here:
/// files reach it through the loader's parser (io/ProblemLoader.h), code through ProblemBuilder.

#include <string>

#include "cmgp/domain/Problem.h"
#include "cmgp/domain/ProblemDescription.h"

namespace cmgp {

/// \name The range of numbers a problem can represent
/// Numbers, and the quantities derived from them, outside these ranges are rejected
/// (problem-format.md: every number and derived quantity finite, counts the program can hold).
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

/// Options of the checks that come from the planner rather than the problem.
struct ProblemLoadOptions {
    /// The start pose may penetrate the environment by at most this much [m].
    double maxPenetration{1e-3};
};

/// \brief The Problem `description` describes, once it keeps every rule of the format, with the
/// derived fields: the object outline (the union of the pieces), the centre of mass (default: the
/// area centroid), each box as its four corners, the planar support limits of a friction
/// coefficient; sourcePath = source.
///
/// Top-level fields are checked in ProblemField order, and a field's first problem is reported in
/// its turn: a missing required field, its description.unreadable, or a broken rule. A number that
/// is not finite is reported as a file would spell it (".inf", "-.inf", ".nan").
/// @throws cmgp::Exception "<source>: <field path>: <what is wrong>", e.g. "p.yaml:
///         environment[2].polygon: polygon is clockwise; list its vertices counter-clockwise"; also
///         if options.maxPenetration is negative or not finite
Problem validateProblem(ProblemDescription description, const std::string& source,
                        const ProblemLoadOptions& options = {});

}  // namespace cmgp
