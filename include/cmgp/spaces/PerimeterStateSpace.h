#pragma once

/**
 * \file
 * \brief One wrap-around arc-length coordinate per finger on the object outline.
 */

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <utility>
#include <vector>

namespace cmgp {

/**
 * \brief The finger part of the manipulation state: for each of n fingers an arc-length coordinate
 * s in [0, L) on the object outline (walked counter-clockwise from its vertex 0), or kOffObject for
 * a finger that is not touching the object.
 *
 * Distance is the L2 norm over the per-finger arc distances min(|ds|, L - |ds|) (a finger on and a
 * finger off the object are L/2 apart); interpolation follows the shortest arc across the seam at
 * s = 0. The default sampler draws uniformly (by length) over the allowed arcs, i.e. the outline
 * without the forbidden segments, and never draws kOffObject.
 */
class PerimeterStateSpace : public ompl::base::StateSpace {
public:
    /// The coordinate value of a finger that does not touch the object.
    static constexpr double kOffObject = -1.0;

    /// The state type: n coordinates.
    class StateType : public ompl::base::State {
    public:
        double* values{nullptr};
        double operator[](unsigned int i) const { return values[i]; }
        double& operator[](unsigned int i) { return values[i]; }
    };

    /**
     * @param[in] fingerCount n >= 1
     * @param[in] perimeter L > 0 [m]
     * @param[in] allowedArcs disjoint [s0, s1] intervals within [0, L] fingers may be sampled on;
     *            empty = the whole outline
     * @throws cmgp::Exception on invalid arguments
     */
    PerimeterStateSpace(unsigned int fingerCount, double perimeter,
                        std::vector<std::pair<double, double>> allowedArcs = {});

    unsigned int fingerCount() const { return fingerCount_; }
    double perimeter() const { return perimeter_; }
    const std::vector<std::pair<double, double>>& allowedArcs() const { return allowedArcs_; }
    /// Total allowed length [m].
    double allowedLength() const { return allowedLength_; }
    /// Maps u in [0, allowedLength) onto the allowed arcs.
    double allowedArcCoordinate(double u) const;
    /// True when s lies on an allowed arc.
    bool isAllowed(double s) const;
    /// Wraps s into [0, L).
    double wrap(double s) const;
    /// The shortest arc distance between two on-object coordinates [m].
    double arcDistance(double a, double b) const;
    static bool isOnObject(double s) { return s != kOffObject; }

    unsigned int getDimension() const override { return fingerCount_; }
    double getMaximumExtent() const override;
    double getMeasure() const override;
    void enforceBounds(ompl::base::State* state) const override;
    bool satisfiesBounds(const ompl::base::State* state) const override;
    void copyState(ompl::base::State* destination, const ompl::base::State* source) const override;
    double distance(const ompl::base::State* state1, const ompl::base::State* state2) const override;
    unsigned int getSerializationLength() const override;
    void serialize(void* serialization, const ompl::base::State* state) const override;
    void deserialize(ompl::base::State* state, const void* serialization) const override;
    bool equalStates(const ompl::base::State* state1, const ompl::base::State* state2) const override;
    void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                     ompl::base::State* state) const override;
    ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
    ompl::base::State* allocState() const override;
    void freeState(ompl::base::State* state) const override;
    double* getValueAddressAtIndex(ompl::base::State* state, unsigned int index) const override;
    void printState(const ompl::base::State* state, std::ostream& out) const override;
    void printSettings(std::ostream& out) const override;
    void registerProjections() override;

private:
    unsigned int fingerCount_;
    double perimeter_;
    std::vector<std::pair<double, double>> allowedArcs_;
    double allowedLength_{0.0};
};

/// Uniform (by length) sampling over the allowed arcs of a PerimeterStateSpace.
class PerimeterStateSampler : public ompl::base::StateSampler {
public:
    explicit PerimeterStateSampler(const PerimeterStateSpace* space);
    void sampleUniform(ompl::base::State* state) override;
    void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
    void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

private:
    /// Moves an on-object coordinate onto the nearest allowed arc.
    double snapToAllowed(double s) const;
    const PerimeterStateSpace* perimeterSpace_;
};

}  // namespace cmgp
