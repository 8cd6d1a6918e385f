#pragma once

/// \file
/// \brief The contact-mode guided sampling-based planner of Cheng, Huang, Hou and Mason.

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "cmgp/common/NumericRange.h"
#include "cmgp/modes/ModeEnumeration.h"
#include "cmgp/planners/ModeGuidedExtension.h"
#include "cmgp/spaces/ContactModeControlSpace.h"
#include "cmgp/spaces/ManipulationStateSpace.h"

namespace cmgp {

/// Where a planner's time goes (seconds of wall time) and how much work it did; safe to read while
/// solve() runs.
struct ContactModePlannerStatistics {
    std::size_t modeEnumerations{0};  ///< tree nodes whose contacts and modes were computed
    std::size_t integrations{0};      ///< FORWARD-INTEGRATE calls
    std::size_t integrationSteps{0};  ///< integration steps taken in all of them
    /// finger relocations integrated (equilibrium held, fingers placed, first step moves the object)
    std::size_t relocations{0};
    double enumerationSeconds{0.0};   ///< contact detection + mode enumeration at tree nodes
    double integrationSeconds{0.0};   ///< forward integration (mode QPs and contact queries inside)
    /// equilibrium tests, finger sampling and the first-step mode QP of relocation candidates
    double relocationSeconds{0.0};
};

/// @anchor gContactModeRRT
/// @par Short description
/// A tree over object poses and finger contacts. Each iteration draws a target pose (the goal
/// with probability goal_bias, else uniform in the bounds), picks the tree node to grow (the
/// nearest node under the weighted SE(2) metric |dp| + w_r |dtheta|, or for goal draws the best
/// node not yet grown toward the goal), enumerates every kinematically feasible contact mode of
/// its environment contacts and, for every mode whose velocity cone contains a motion toward the
/// target (a 3-variable projection, the authors' kinematic pre-check), computes the closest
/// feasible object motion with the fingers held (CLOSEST-FEASIBLE-VEL); when the fingers cannot
/// move the object it relocates a random subset of them to sampled collision-free outline points,
/// accepted only if the kept fingers and the environment hold the object in static equilibrium
/// and the first step's mode QP moves the object with the new fingers (CHANGE-MANIP-CONTACT); then
/// it integrates the motion on the mode's manifold (FORWARD-INTEGRATE), ending the edge early where
/// it enters the goal region, and adds the new node. A relocation is the first part of its node's
/// edge (a relocate control into a state that is not a tree node, then the move), as the fingers of
/// an edge in the authors' tree: tree nodes and the node count are object poses reached by moves,
/// plus the start. This is the paper's Algorithm 2.
/// Edges are OMPL controls (ContactModeControlSpace) with durations in integration steps, so the
/// solution is a control::PathControl that OMPL re-propagates exactly.
///
/// Usable on its own with any control::SpaceInformation over a ManipulationStateSpace and a
/// ContactModeControlSpace (ManipulationSetup builds one), in tools::Benchmark, tools::ParallelPlan
/// and with any ompl::base::Goal; goal draws need a GoalSampleableRegion. Parameters declared to
/// OMPL: goal_bias, rotation_weight, relocation_attempts, stability_margin_threshold,
/// duplicate_distance, grasp_candidates. The planner contract in full: docs/ompl.md section 1.
/// @par External documentation
/// X. Cheng, E. Huang, Y. Hou, M. T. Mason, Contact Mode Guided Sampling-Based Planning for
/// Quasistatic Dexterous Manipulation in 2D, IEEE International Conference on Robotics and
/// Automation (ICRA), 2021.
class ContactModeRRT : public ompl::base::Planner {
public:
    /// When growNode() tries CHANGE-MANIP-CONTACT under a mode.
    enum class Relocation {
        kWhenHeldCannotMove,  ///< only when the held fingers cannot move the object (Algorithm 2)
        /// also when the held fingers' motion stops short of the target: the grasp the motion
        /// still ahead needs is chosen while the object can still be regrasped (goal expansion)
        kWhenHeldFallsShort,
        kAlways,  ///< before every integration, keeping all fingers allowed (Algorithm 3)
    };

    /// A parameter declared to OMPL and the values its setter accepts (anything else throws).
    struct ParameterRange {
        const char* name;             ///< e.g. "goal_bias"
        NumericRange range;           ///< what the setter accepts; anything else throws
        const char* rangeSuggestion;  ///< OMPL's "low:step:high" suggestion for tuning tools
    };
    /// The table the setters check, one row per parameter named in the class comment.
    static const std::vector<ParameterRange>& parameterRanges();

    /// `si` must be over a ManipulationStateSpace and a ContactModeControlSpace; setup() checks.
    explicit ContactModeRRT(const ompl::control::SpaceInformationPtr& si, const std::string& name = "ContactModeRRT");
    ~ContactModeRRT() override;

    /// \brief Grows the tree until a node satisfies the goal or `ptc` holds (polled between node
    /// expansions and inside integrations). Nothing escapes: an exception inside is logged with
    /// OMPL_ERROR and returned as CRASH.
    /// @return EXACT_SOLUTION (the path to the goal node is added to the problem definition),
    /// APPROXIMATE_SOLUTION (the path to the node nearest the goal), INVALID_START, TIMEOUT or CRASH
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    /// Frees the tree and resets every counter and statistic; the parameters stay.
    void clear() override;
    /// \brief Checks the spaces and creates the nearest-neighbour structure.
    /// @throws cmgp::Exception if the state space is not a ManipulationStateSpace or the control
    /// space is not a ContactModeControlSpace (and as ompl::base::Planner::setup())
    void setup() override;
    /// \brief The tree: start vertices, one edge per vertex (with its control and step count when
    /// `data` is an ompl::control::PlannerData; the relocated state inside a relocation edge is a
    /// vertex too, though not a tree node), the goal vertex when solved, and the properties
    /// "tree nodes", "path nodes", "path contact modes" and "relocations".
    void getPlannerData(ompl::base::PlannerData& data) const override;

    // Each setter throws cmgp::Exception for a value outside its parameterRanges() row.

    /// `goal_bias`: the probability in [0, 1] of drawing the goal as the target.
    void setGoalBias(double goalBias);
    /// See setGoalBias().
    double getGoalBias() const { return goalBias_; }
    /// `rotation_weight`: w_r [m/rad] > 0 of the nearest-neighbour metric |dp| + w_r |dtheta|. Read
    /// by the metric at every query, so change it only on an empty tree.
    void setRotationWeight(double rotationWeight);
    /// w_r [m/rad].
    double getRotationWeight() const { return rotationWeight_; }
    /// `relocation_attempts`: finger relocations tried per mode when the fingers cannot move the object.
    void setRelocationAttempts(unsigned int attempts);
    /// See setRelocationAttempts().
    unsigned int getRelocationAttempts() const { return relocationAttempts_; }
    /// `stability_margin_threshold`: the minimum geometric stability margin [N, scaled wrench
    /// units] of an edge's mode and fingers; negative = no filter.
    void setStabilityMarginThreshold(double threshold);
    /// [N]; negative = no filter.
    double getStabilityMarginThreshold() const { return stabilityMarginThreshold_; }
    /// `duplicate_distance` [l] >= 0: a new node closer than this times the object's characteristic
    /// length l (eq. 8 metric) to a node with the same fingers is a duplicate and not added.
    /// Relative, so that a problem scaled down keeps distinct nodes distinct.
    void setDuplicateDistance(double distance);
    /// [l].
    double getDuplicateDistance() const { return duplicateDistance_; }
    /// `grasp_candidates` in [1, 1000]: the grasp choice of a relocation, how many relocated grasps
    /// are integrated before the one whose motion ends nearest the target is kept
    /// (ModeGuidedExtension::Settings::graspCandidates); 1 keeps the first grasp that moves the object.
    void setGraspCandidates(unsigned int candidates);
    /// See setGraspCandidates().
    unsigned int getGraspCandidates() const { return graspCandidates_; }

    // The counters are safe to read while solve() runs.

    /// Including the start.
    std::size_t treeNodes() const { return treeNodes_.load(); }
    /// Since the last clear().
    std::size_t iterations() const { return iterations_.load(); }
    /// Relocations integrated: candidates whose kept fingers held the object, whose fingers were
    /// placed and whose first step moves the object.
    std::size_t relocations() const;
    /// Integration steps taken in all FORWARD-INTEGRATE calls.
    std::size_t integrationSteps() const;
    /// Nodes on the last solution path (exact or approximate), including the start; 0 before one.
    std::size_t pathNodes() const { return pathNodes_.load(); }
    /// Contact modes on the last solution path (pathStatistics()); 0 before one.
    std::size_t pathContactModes() const { return pathContactModes_.load(); }
    /// Reset by clear().
    ContactModePlannerStatistics statistics() const;

protected:
    /// A tree node: the state reached and the edge (control, duration in steps) from its parent.
    struct Motion {
        ompl::base::State* state{nullptr};          ///< the state reached, owned by the planner
        ompl::control::Control* control{nullptr};   ///< the edge's control; null for a start node
        unsigned int steps{0};                      ///< the edge's duration in propagation steps
        Motion* parent{nullptr};                    ///< null for a start node
        Pose2 pose;                      ///< object pose of `state`
        bool goalExpanded{false};        ///< already grown toward the goal
        /// A relocation's state (the parent's pose, new fingers): the first half of its child's
        /// edge, as the fingers of an edge in the authors' tree. Not a tree node: not counted, never
        /// grown, not a nearest neighbour.
        bool intermediate{false};
        std::optional<std::vector<Contact>> contacts_W;  ///< environment contacts (lazily)
        std::optional<std::vector<EnumeratedMode>> modes;  ///< their modes (lazily)
    };

    /// One iteration of Algorithm 2: pick a target and the nodes to grow, and grow them.
    virtual void iterate(const ompl::base::PlannerTerminationCondition& ptc);

    /// \brief Grows `node` toward the pose `target` under every mode of its contacts (computed once
    /// per node), relocating the fingers as `relocation` says.
    /// @return false once a node satisfies the goal
    bool growNode(Motion* node, const Pose2& target, Relocation relocation,
                  const ompl::base::PlannerTerminationCondition& ptc);

    /// X_WO with x, y, theta uniform in the problem's bounds.
    Pose2 sampleTargetPose();
    /// The goal (a GoalSampleableRegion) as a target for `node`: a ManipulationGoal's pose with its
    /// unconstrained axes taken from the node's pose, or the pose of one sample of another goal.
    Pose2 goalTargetFor(const Motion& node) const;

    std::vector<std::unique_ptr<Motion>> motions_;  ///< every node, in insertion order
    std::atomic<std::size_t> iterations_{0};  ///< iterations since the last clear()
    ompl::RNG rng_;                 ///< the planner's random numbers (seeded through ompl::RNG)
    const ManipulationStateSpace* space_{nullptr};  ///< the state space, set by setup()

private:
    /// A node reached from `parent` (null: a start) by an edge of `kind` lasting `steps`; the
    /// caller fills the rest of its control.
    Motion* addMotion(Motion* parent, const ompl::base::State* state, ContactModeControlSpace::Kind kind,
                      unsigned int steps);
    const std::vector<EnumeratedMode>& modesOf(Motion* node);
    bool isDuplicate(const Pose2& pose, const ompl::base::State* state) const;
    /// Adds the extension's edge from `node` (a relocation into an intermediate state, then the
    /// move) unless its end duplicates a node. @return the node reached, or null
    Motion* addEdge(Motion* node, const ExtensionEdge& edge);
    /// Records a node: goal test, goal queue. @return true when it satisfies the goal
    bool registerNode(Motion* motion);
    void freeMemory();
    void buildSolution(Motion* goalMotion, bool approximate, double distance);

    double goalBias_{0.75};
    double rotationWeight_{1.0};
    unsigned int relocationAttempts_{8};
    double stabilityMarginThreshold_{-1.0};
    double duplicateDistance_{1e-2};
    unsigned int graspCandidates_{1};

    const ompl::control::SpaceInformation* siC_{nullptr};  ///< si_ as control space information (setup())
    std::unique_ptr<ModeGuidedExtension> extension_;  ///< the extension step (setup())

    std::shared_ptr<ompl::NearestNeighbors<Motion*>> nn_;
    std::multimap<double, Motion*> goalQueue_;  ///< not yet goal-expanded nodes by goal distance
    Motion* solution_{nullptr};
    Motion* approximation_{nullptr};
    double approximationDistance_{0.0};

    std::atomic<std::size_t> treeNodes_{0};
    std::atomic<std::size_t> modeEnumerations_{0};
    std::atomic<double> enumerationSeconds_{0.0};
    std::atomic<std::size_t> pathNodes_{0};
    std::atomic<std::size_t> pathContactModes_{0};
};

/// @anchor gContactModeTree
/// @par Short description
/// The probabilistically complete variant (the paper's Algorithm 3): each iteration draws one target
/// and grows EVERY node of the tree under every contact mode, with a finger relocation (including
/// "keep all fingers") before every integration. Slower than ContactModeRRT; offered for
/// completeness tests and small problems.
/// @par External documentation
/// X. Cheng, E. Huang, Y. Hou, M. T. Mason, ICRA 2021 (see ContactModeRRT).
class ContactModeTree : public ContactModeRRT {
public:
    /// Named "ContactModeTree"; `si` as for ContactModeRRT.
    explicit ContactModeTree(const ompl::control::SpaceInformationPtr& si);

protected:
    /// One iteration of Algorithm 3: one target (the goal with probability goal_bias), every node
    /// present at the start of the iteration grown toward it.
    void iterate(const ompl::base::PlannerTerminationCondition& ptc) override;
};

}  // namespace cmgp
