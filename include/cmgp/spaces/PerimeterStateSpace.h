#pragma once

/**
 * \file
 * \brief One wrap-around arc-length coordinate per finger on the object outline.
 */

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <optional>
#include <utility>
#include <vector>

namespace cmgp {

/**
 * \brief The finger part of the manipulation state: for each of n fingers an arc-length coordinate
 * s in [0, L) on the object outline (walked counter-clockwise from its vertex 0), or none for a
 * finger that is not touching the object.
 *
 * Distance is the L2 norm over the per-finger arc distances min(|ds|, L - |ds|) (a finger on and a
 * finger off the object are L/2 apart); interpolation follows the shortest arc across the seam at
 * s = 0. The default sampler draws uniformly (by length) over the allowed arcs, i.e. the outline
 * without the forbidden segments, and never lifts a finger off.
 */
class PerimeterStateSpace : public ompl::base::StateSpace {
public:
    /**
     * \brief A finger as OMPL sees it, a real number (state values, serialized controls): the arc
     * coordinate, or a negative sentinel outside [0, L) when off the object, so that bounds,
     * distance and interpolation can tell the two apart. This pair is the only place that knows
     * the sentinel.
     * @param[in] s arc coordinate [m] in [0, L), or empty when off the object
     * @return the value stored
     */
    static double encode(std::optional<double> s) { return s.value_or(kOffObject); }
    /// @param[in] value a value from encode()
    /// @return the arc coordinate [m], or empty when off the object
    static std::optional<double> decode(double value) {
        return isOnObject(value) ? std::optional<double>(value) : std::nullopt;
    }

    /// \brief The state type: n encoded coordinates; read and write them with coordinate() and
    /// setCoordinate().
    class StateType : public ompl::base::State {
    public:
        double* values{nullptr};  ///< n encode()d coordinates, owned by the space
        /// @param[in] i finger index, < n (not checked)
        /// @return s_i [m] in [0, L), or empty when finger i is off the object
        std::optional<double> coordinate(unsigned int i) const { return decode(values[i]); }
        /// @param[in] i finger index, < n (not checked)
        /// @param[in] s arc coordinate [m] in [0, L), or empty to lift finger i off the object
        void setCoordinate(unsigned int i, std::optional<double> s) { values[i] = encode(s); }
    };

    /**
     * \brief The space of n finger coordinates on an outline of length L.
     * @param[in] fingerCount n >= 1
     * @param[in] perimeter L > 0 [m]
     * @param[in] allowedArcs disjoint [s0, s1] intervals within [0, L] [m] fingers may be sampled on
     *            (sorted here); empty = the whole outline
     * @throws cmgp::Exception if n = 0, L is not positive and finite, or the arcs overlap, are
     *         empty or leave [0, L]
     */
    PerimeterStateSpace(unsigned int fingerCount, double perimeter,
                        std::vector<std::pair<double, double>> allowedArcs = {});

    /// \brief The number of fingers.
    /// @return n
    unsigned int fingerCount() const { return fingerCount_; }
    /// \brief The outline length.
    /// @return L [m]
    double perimeter() const { return perimeter_; }
    /// \brief The arcs fingers are sampled on.
    /// @return sorted, disjoint [s0, s1] intervals within [0, L] [m]
    const std::vector<std::pair<double, double>>& allowedArcs() const { return allowedArcs_; }
    /// \brief The total allowed length.
    /// @return the sum of s1 - s0 over the allowed arcs [m]
    double allowedLength() const { return allowedLength_; }
    /// \brief Maps a length along the allowed arcs onto the outline (arcs concatenated in order).
    /// @param[in] u length [m] in [0, allowedLength()); larger values map to the end of the last arc
    /// @return the arc coordinate s in [0, L) [m]
    double allowedArcCoordinate(double u) const;
    /// \brief Whether a coordinate lies on an allowed arc (ends included; s = 0 also counts as L).
    /// @param[in] s arc coordinate in [0, L) [m]
    /// @return true when some allowed arc contains s
    bool isAllowed(double s) const;
    /// \brief Wraps a coordinate onto the outline.
    /// @param[in] s any arc coordinate [m]
    /// @return s modulo L, in [0, L) [m]
    double wrap(double s) const;
    /// \brief The shortest arc distance between two on-object coordinates.
    /// @param[in] a coordinate in [0, L) [m]
    /// @param[in] b coordinate in [0, L) [m]
    /// @return min(|a - b|, L - |a - b|) [m]
    double arcDistance(double a, double b) const;

    /// \brief The dimension.
    /// @return n
    unsigned int getDimension() const override { return fingerCount_; }
    /// \brief The largest possible distance().
    /// @return sqrt(n) L / 2 [m]
    double getMaximumExtent() const override;
    /// \brief The volume of the space.
    /// @return L^n [m^n]
    double getMeasure() const override;
    /// \brief Wraps every on-object coordinate into [0, L); fingers off the object stay off.
    /// @param[in,out] state a state of this space
    void enforceBounds(ompl::base::State* state) const override;
    /// \brief Whether every finger is off the object or in [0, L).
    /// @param[in] state a state of this space
    /// @return true when within bounds
    bool satisfiesBounds(const ompl::base::State* state) const override;
    /// \brief Copies the n coordinates.
    /// @param[out] destination a state of this space
    /// @param[in] source a state of this space
    void copyState(ompl::base::State* destination, const ompl::base::State* source) const override;
    /**
     * \brief The L2 norm of the per-finger distances: arcDistance() for two on-object fingers, L / 2
     * for one on and one off, 0 for two off.
     * @param[in] state1 a state of this space
     * @param[in] state2 a state of this space
     * @return the distance [m]
     */
    double distance(const ompl::base::State* state1, const ompl::base::State* state2) const override;
    /// \brief The size of a serialised state.
    /// @return n * sizeof(double) bytes
    unsigned int getSerializationLength() const override;
    /// \brief Writes the n coordinates as raw doubles.
    /// @param[out] serialization getSerializationLength() bytes
    /// @param[in] state a state of this space
    void serialize(void* serialization, const ompl::base::State* state) const override;
    /// \brief Reads the n coordinates written by serialize().
    /// @param[out] state a state of this space
    /// @param[in] serialization getSerializationLength() bytes
    void deserialize(ompl::base::State* state, const void* serialization) const override;
    /// \brief Equality: the same fingers on the object, each within 1e-12 L of the other.
    /// @param[in] state1 a state of this space
    /// @param[in] state2 a state of this space
    /// @return true when equal
    bool equalStates(const ompl::base::State* state1, const ompl::base::State* state2) const override;
    /**
     * \brief Per finger: along the shortest arc (across the seam at s = 0) when both ends are on the
     * object; otherwise a switch from `from` to `to` at t = 0.5.
     * @param[in] from a state of this space
     * @param[in] to a state of this space
     * @param[in] t fraction in [0, 1]
     * @param[out] state the interpolated state
     */
    void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                     ompl::base::State* state) const override;
    /// \brief The default sampler.
    /// @return a PerimeterStateSampler of this space
    ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
    /// \brief Allocates a state with every finger off the object.
    /// @return a new state; release it with freeState()
    ompl::base::State* allocState() const override;
    /// \brief Releases a state from allocState().
    /// @param[in] state the state
    void freeState(ompl::base::State* state) const override;
    /// \brief The address of one coordinate.
    /// @param[in] state a state of this space
    /// @param[in] index finger index
    /// @return &values[index], or nullptr when index >= n
    double* getValueAddressAtIndex(ompl::base::State* state, unsigned int index) const override;
    /// \brief Prints "PerimeterState [s_0 ... s_{n-1}]", "off" for a finger off the object.
    /// @param[in] state a state of this space
    /// @param[in,out] out the stream
    void printState(const ompl::base::State* state, std::ostream& out) const override;
    /// \brief Prints the name, n, L and the allowed length.
    /// @param[in,out] out the stream
    void printSettings(std::ostream& out) const override;
    /// \brief Registers the default projection: the first min(2, n) coordinates (-L when off the
    /// object), cells of L / 20.
    void registerProjections() override;

private:
    // encode() of a finger off the object.
    static constexpr double kOffObject = -1.0;
    static bool isOnObject(double value) { return value != kOffObject; }

    unsigned int fingerCount_;
    double perimeter_;
    std::vector<std::pair<double, double>> allowedArcs_;
    double allowedLength_{0.0};
};

/// \brief Uniform (by length) sampling over the allowed arcs of a PerimeterStateSpace.
class PerimeterStateSampler : public ompl::base::StateSampler {
public:
    /// \brief A sampler of `space`.
    /// @param[in] space the space; must outlive the sampler
    explicit PerimeterStateSampler(const PerimeterStateSpace* space);
    /// \brief Every finger uniformly (by length) on the allowed arcs; never off the object.
    /// @param[out] state a state of the space
    void sampleUniform(ompl::base::State* state) override;
    /**
     * \brief Each on-object finger of `near` moved uniformly within +-distance along the outline,
     * then snapped to the nearest allowed arc end if off the allowed arcs; fingers off the object
     * stay off.
     * @param[out] state a state of the space
     * @param[in] near the centre state
     * @param[in] distance half-width of the arc interval [m]
     */
    void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
    /**
     * \brief Each on-object finger of `mean` moved by a Gaussian arc offset, then snapped as in
     * sampleUniformNear(); fingers off the object stay off.
     * @param[out] state a state of the space
     * @param[in] mean the mean state
     * @param[in] stdDev standard deviation of the arc offset [m]
     */
    void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

private:
    /// Moves an on-object coordinate onto the nearest allowed arc.
    double snapToAllowed(double s) const;
    const PerimeterStateSpace* perimeterSpace_;
};

}  // namespace cmgp
