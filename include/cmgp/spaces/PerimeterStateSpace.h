#pragma once

/// \file
/// \brief One wrap-around arc-length coordinate per finger on the object outline.

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <optional>
#include <utility>
#include <vector>

namespace cmgp {

/// \brief The finger part of the manipulation state: per finger an arc-length coordinate s in [0, L)
/// on the object outline (counter-clockwise from its vertex 0), or none while it is off the object;
/// a real vector space cannot wrap across the seam at s = 0 (docs/ompl.md section 4.2).
class PerimeterStateSpace : public ompl::base::StateSpace {
public:
    /// \brief A finger as OMPL stores it (state values, serialized controls): s, or a sentinel outside
    /// [0, L) when off the object. This pair is the only code that knows the sentinel.
    static double encode(std::optional<double> s) { return s.value_or(kOffObject); }
    /// \brief The arc coordinate [m] of an encode()d value, or empty when off the object.
    static std::optional<double> decode(double value) {
        return isOnObject(value) ? std::optional<double>(value) : std::nullopt;
    }

    /// \brief The state type: n encoded coordinates.
    class StateType : public ompl::base::State {
    public:
        double* values{nullptr};  ///< n encode()d coordinates, owned by the space
        /// \brief s_i [m] in [0, L), or empty when finger i is off the object; i < n is not checked.
        std::optional<double> coordinate(unsigned int i) const { return decode(values[i]); }
        /// \brief Sets s_i [m] in [0, L), or lifts finger i off the object; i < n is not checked.
        void setCoordinate(unsigned int i, std::optional<double> s) { values[i] = encode(s); }
    };

    /// \brief n fingers on an outline of length L [m], sampled on the disjoint allowedArcs [s0, s1] [m]
    /// (sorted here; empty = the whole outline).
    /// @throws cmgp::Exception if n = 0, L is not positive and finite, or the arcs overlap, are
    ///         empty or leave [0, L]
    PerimeterStateSpace(unsigned int fingerCount, double perimeter,
                        std::vector<std::pair<double, double>> allowedArcs = {});

    unsigned int fingerCount() const { return fingerCount_; }  ///< n
    double perimeter() const { return perimeter_; }  ///< the outline length L [m]
    /// \brief The arcs fingers are sampled on: sorted, disjoint [s0, s1] within [0, L] [m].
    const std::vector<std::pair<double, double>>& allowedArcs() const { return allowedArcs_; }
    double allowedLength() const { return allowedLength_; }  ///< the sum of s1 - s0 over the allowed arcs [m]
    /// \brief The arc coordinate s in [0, L) at length u [m] along the allowed arcs, concatenated in
    /// order; u beyond allowedLength() maps to the end of the last arc.
    double allowedArcCoordinate(double u) const;
    bool isAllowed(double s) const;  ///< whether an allowed arc contains s [m] (ends included; s = 0 also counts as L)
    double wrap(double s) const;  ///< s modulo L, in [0, L) [m]
    double arcDistance(double a, double b) const;  ///< min(|a - b|, L - |a - b|) [m] for on-object coordinates a, b

    unsigned int getDimension() const override { return fingerCount_; }  ///< n
    double getMaximumExtent() const override;  ///< sqrt(n) L / 2 [m], the largest distance()
    double getMeasure() const override;  ///< L^n [m^n]
    /// \brief Wraps every on-object coordinate into [0, L); fingers off the object stay off.
    void enforceBounds(ompl::base::State* state) const override;
    /// \brief Whether every finger is off the object or in [0, L).
    bool satisfiesBounds(const ompl::base::State* state) const override;
    /// \brief Copies the n coordinates.
    void copyState(ompl::base::State* destination, const ompl::base::State* source) const override;
    /// \brief The L2 norm [m] of the per-finger distances: arcDistance() for two on-object fingers,
    /// L / 2 for one on and one off, 0 for two off.
    double distance(const ompl::base::State* state1, const ompl::base::State* state2) const override;
    unsigned int getSerializationLength() const override;  ///< n * sizeof(double) bytes
    /// \brief Writes the n coordinates as raw doubles.
    void serialize(void* serialization, const ompl::base::State* state) const override;
    /// \brief Reads the n coordinates written by serialize().
    void deserialize(ompl::base::State* state, const void* serialization) const override;
    /// \brief The same fingers on the object, each within 1e-12 L of the other.
    bool equalStates(const ompl::base::State* state1, const ompl::base::State* state2) const override;
    /// \brief Per finger: along the shortest arc (across the seam at s = 0) when both ends are on the
    /// object; otherwise a switch from `from` to `to` at t = 0.5.
    void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                     ompl::base::State* state) const override;
    ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;  ///< a PerimeterStateSampler of this space
    /// \brief A new state with every finger off the object; release it with freeState().
    ompl::base::State* allocState() const override;
    void freeState(ompl::base::State* state) const override;  ///< releases a state from allocState()
    /// \brief &values[index], or nullptr when index >= n.
    double* getValueAddressAtIndex(ompl::base::State* state, unsigned int index) const override;
    /// \brief Prints "PerimeterState [s_0 ... s_{n-1}]", "off" for a finger off the object.
    void printState(const ompl::base::State* state, std::ostream& out) const override;
    void printSettings(std::ostream& out) const override;  ///< prints the name, n, L and the allowed length
    /// \brief The default projection: the first min(2, n) coordinates (-L when off), cells of L / 20.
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
    explicit PerimeterStateSampler(const PerimeterStateSpace* space);  ///< `space` must outlive the sampler
    /// \brief Every finger uniformly (by length) on the allowed arcs; never off the object.
    void sampleUniform(ompl::base::State* state) override;
    /// \brief Each on-object finger of `near` moved uniformly within +-distance [m] along the outline,
    /// then snapped to the nearest allowed arc end if off the allowed arcs; fingers off stay off.
    void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
    /// \brief As sampleUniformNear(), with a Gaussian arc offset of deviation stdDev [m].
    void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

private:
    double snapToAllowed(double s) const;  ///< moves an on-object coordinate onto the nearest allowed arc
    const PerimeterStateSpace* perimeterSpace_;
};

}  // namespace cmgp
