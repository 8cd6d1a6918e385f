#pragma once

/**
 * \file
 * \brief The contact-mode guided sampling-based planner of Cheng, Huang, Hou and Mason.
 */

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "cmgp/modes/ModeEnumeration.h"
#include "cmgp/spaces/ContactModeControlSpace.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// Where a planner's time goes (seconds of wall time) and how much work it did; safe to read while
/// solve() runs.
struct ContactModePlannerStatistics {
    std::size_t modeEnumerations{0};
    std::size_t integrations{0};
    std::size_t integrationSteps{0};
    std::size_t relocations{0};
    double enumerationSeconds{0.0};   ///< contact detection + mode enumeration at tree nodes
    double integrationSeconds{0.0};   ///< forward integration (mode QPs and contact queries inside)
    double relocationSeconds{0.0};    ///< equilibrium tests and finger sampling of relocations
};

/**
 * @anchor gContactModeRRT
 * @par Short description
 * A tree over object poses and finger contacts. Each iteration draws a target pose (the goal
 * with probability goal_bias, else uniform in the bounds), picks the tree node to grow (the
 * nearest node under the weighted SE(2) metric |dp| + w_r |dtheta|, or for goal draws the best
 * node not yet grown toward the goal), enumerates every kinematically feasible contact mode of
 * its environment contacts and, for every mode, computes the closest feasible object motion with
 * the fingers held (CLOSEST-FEASIBLE-VEL); when the fingers cannot move the object it relocates a
 * random subset of them to sampled collision-free outline points, accepted only if the kept
 * fingers and the environment hold the object in static equilibrium (CHANGE-MANIP-CONTACT); then
 * it integrates the motion on the mode's manifold (FORWARD-INTEGRATE) and adds the new node with
 * its edge (relocations are edges of their own). This is the paper's Algorithm 2.
 * Edges are OMPL controls (ContactModeControlSpace) with durations in integration steps, so the
 * solution is a control::PathControl that OMPL re-propagates exactly.
 * @par External documentation
 * X. Cheng, E. Huang, Y. Hou, M. T. Mason, Contact Mode Guided Sampling-Based Planning for
 * Quasistatic Dexterous Manipulation in 2D, IEEE International Conference on Robotics and
 * Automation (ICRA), 2021.
 */
class ContactModeRRT : public ompl::base::Planner {
public:
    /// @param[in] si control space information over a ManipulationStateSpace and ContactModeControlSpace
    explicit ContactModeRRT(const ompl::control::SpaceInformationPtr& si, const std::string& name = "ContactModeRRT");
    ~ContactModeRRT() override;

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// Probability of drawing the goal as the target, in [0, 1].
    void setGoalBias(double goalBias);
    double getGoalBias() const { return goalBias_; }
    /// w_r of the nearest-neighbour metric |dp| + w_r |dtheta| [m/rad], > 0.
    void setRotationWeight(double rotationWeight);
    double getRotationWeight() const { return rotationWeight_; }
    /// Finger relocations tried per mode when the fingers cannot move the object, >= 0.
    void setRelocationAttempts(unsigned int attempts);
    unsigned int getRelocationAttempts() const { return relocationAttempts_; }
    /// Minimum geometric stability margin of an edge's mode and fingers; negative = no filter.
    void setStabilityMarginThreshold(double threshold);
    double getStabilityMarginThreshold() const { return stabilityMarginThreshold_; }
    /// A new node closer than this (eq. 8 metric) to a node with the same fingers is a duplicate.
    void setDuplicateDistance(double distance);
    double getDuplicateDistance() const { return duplicateDistance_; }

    /// Number of nodes in the tree (safe to read while solve() runs).
    std::size_t treeNodes() const { return treeNodes_.load(); }
    std::size_t iterations() const { return iterations_.load(); }
    std::size_t relocations() const { return relocations_.load(); }
    std::size_t integrationSteps() const { return integrationSteps_.load(); }
    /// Statistics of the last solution path: nodes and distinct contact modes along it.
    std::size_t pathNodes() const { return pathNodes_.load(); }
    std::size_t pathContactModes() const { return pathContactModes_.load(); }
    /// Work and time spent so far (reset by clear()).
    ContactModePlannerStatistics statistics() const;

protected:
    /// A tree node: the state reached, the edge (control, duration in steps) from its parent.
    struct Motion {
        ompl::base::State* state{nullptr};
        ompl::control::Control* control{nullptr};
        unsigned int steps{0};
        Motion* parent{nullptr};
        Pose2 pose;                      ///< object pose of `state`
        bool goalExpanded{false};        ///< already grown toward the goal
        std::optional<std::vector<Contact>> contacts_W;  ///< environment contacts (lazily)
        std::optional<std::vector<EnumeratedMode>> modes;  ///< their modes (lazily)
    };

    /// One iteration: pick a target and the nodes to grow, and grow them.
    virtual void iterate(const ompl::base::PlannerTerminationCondition& ptc);

    /// Grows `node` toward `target` under every mode of its contacts. @return false once the goal is reached
    bool growNode(Motion* node, const Pose2& target, bool alwaysRelocate,
                  const ompl::base::PlannerTerminationCondition& ptc);

    /// Draws a uniformly random target pose in the problem's bounds.
    Pose2 sampleTargetPose();
    /// The goal pose as a target for `node` (ignored goal axes take the node's value).
    Pose2 goalTargetFor(const Motion& node) const;

    std::vector<Motion*> motions_;  ///< every node, in insertion order
    std::atomic<std::size_t> iterations_{0};
    ompl::RNG rng_;
    const ManipulationStateSpace* space_{nullptr};

private:
    Motion* addMotion(Motion* parent, const ompl::base::State* state, const ompl::control::Control* control,
                      unsigned int steps);
    const std::vector<EnumeratedMode>& modesOf(Motion* node);
    bool isDuplicate(const Pose2& pose, const ompl::base::State* state) const;
    /// True when only the zero twist realises `mode` at the node's contacts (nothing can move it).
    bool immobile(const Motion& node, const ContactMode& mode) const;
    /// FORWARD-INTEGRATE with the statistics recorded.
    IntegrationResult integrate(const Pose2& start, const ContactMode& mode, const std::vector<Contact>& fingers_O,
                                const Pose2& target, const ompl::base::PlannerTerminationCondition& ptc);
    /// Integrates `mode` from `node` with `fingers_O`; adds the move node. @return the node, or null
    Motion* tryMove(Motion* node, Motion* moveParent, const ContactMode& mode, const std::vector<Contact>& fingers_O,
                    const Pose2& target, const ompl::base::PlannerTerminationCondition& ptc);
    /// CHANGE-MANIP-CONTACT's sampling: if the kept fingers and the environment hold the node in
    /// static equilibrium, draws collision-free outline points for the fingers in `subset` into
    /// `relocated`. @return false when equilibrium fails or a finger finds no valid point
    bool relocateFingers(const Motion& node, int subset, const std::vector<Contact>& environment_O,
                         const std::vector<Contact>& kept, ompl::base::State* relocated);
    bool tryRelocations(Motion* node, const EnumeratedMode& mode, const Pose2& target, bool allowKeepAll,
                        const ompl::base::PlannerTerminationCondition& ptc);
    bool passesStabilityFilter(const Motion& node, const ContactMode& mode,
                               const std::vector<Contact>& fingers_O);
    /// Records a node: goal test, goal queue. @return true when it satisfies the goal
    bool registerNode(Motion* motion);
    void freeMemory();
    void buildSolution(Motion* goalMotion, bool approximate, double distance);

    double goalBias_{0.5};
    double rotationWeight_{1.0};
    unsigned int relocationAttempts_{8};
    double stabilityMarginThreshold_{-1.0};
    double duplicateDistance_{1e-3};

    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    std::multimap<double, Motion*> goalQueue_;  ///< not yet goal-expanded nodes by goal distance
    Motion* solution_{nullptr};
    Motion* approximation_{nullptr};
    double approximationDistance_{0.0};

    std::atomic<std::size_t> treeNodes_{0};
    std::atomic<std::size_t> relocations_{0};
    std::atomic<std::size_t> integrationSteps_{0};
    std::atomic<std::size_t> modeEnumerations_{0};
    std::atomic<std::size_t> integrations_{0};
    std::atomic<double> enumerationSeconds_{0.0};
    std::atomic<double> integrationSeconds_{0.0};
    std::atomic<double> relocationSeconds_{0.0};
    std::atomic<std::size_t> pathNodes_{0};
    std::atomic<std::size_t> pathContactModes_{0};
};

/**
 * @anchor gContactModeTree
 * @par Short description
 * The probabilistically complete variant (the paper's Algorithm 3): each iteration draws one target
 * and grows EVERY node of the tree under every contact mode, with a finger relocation (including
 * "keep all fingers") before every integration. Slower than ContactModeRRT; offered for
 * completeness tests and small problems.
 * @par External documentation
 * X. Cheng, E. Huang, Y. Hou, M. T. Mason, ICRA 2021 (see ContactModeRRT).
 */
class ContactModeTree : public ContactModeRRT {
public:
    explicit ContactModeTree(const ompl::control::SpaceInformationPtr& si);

protected:
    void iterate(const ompl::base::PlannerTerminationCondition& ptc) override;
};

}  // namespace cmgp
