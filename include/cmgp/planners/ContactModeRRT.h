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

/// Where a planner's wall time [s] goes and how much work it did; safe to read while solve() runs.
struct ContactModePlannerStatistics {
    std::size_t modeEnumerations{0};  ///< tree nodes whose contacts and modes were computed
    std::size_t integrations{0};      ///< FORWARD-INTEGRATE calls
    std::size_t integrationSteps{0};  ///< integration steps taken in all of them
    /// relocated candidates integrated (kept fingers held, fingers placed, first step moves)
    std::size_t relocations{0};
    double enumerationSeconds{0.0};   ///< contact detection + mode enumeration at tree nodes
    double integrationSeconds{0.0};   ///< forward integration (mode QPs and contact queries inside)
    /// equilibrium tests, finger sampling and the first-step mode QP of relocation candidates
    double relocationSeconds{0.0};
};

/// @anchor gContactModeRRT
/// @par Short description
/// The paper's Algorithm 2 over object poses and finger contacts. Each iteration draws a target (the
/// goal with probability goal_bias, else uniform in the bounds) and grows the nearest node (|dp| + w_r
/// |dtheta|; for a goal draw, the node nearest the goal not yet grown toward it) under each contact mode
/// the kinematic pre-check keeps: CLOSEST-FEASIBLE-VEL with the fingers held, CHANGE-MANIP-CONTACT when
/// they cannot move the object (see Relocation), then FORWARD-INTEGRATE up to the goal region
/// (docs/mechanics.md sections 4-7). A relocation opens its node's edge and is not a tree node. Edges
/// last whole integration steps, so OMPL re-propagates the control::PathControl solution exactly; goal
/// draws need a GoalSampleableRegion. Parameters and the planner contract: docs/ompl.md section 1.
/// @par External documentation
/// X. Cheng, E. Huang, Y. Hou, M. T. Mason, Contact Mode Guided Sampling-Based Planning for
/// Quasistatic Dexterous Manipulation in 2D, ICRA 2021.
class ContactModeRRT : public ompl::base::Planner {
public:
    /// When growNode() tries CHANGE-MANIP-CONTACT under a mode.
    enum class Relocation {
        kWhenHeldCannotMove,  ///< only when the held fingers cannot move the object (Algorithm 2)
        /// also when the held motion stops short, to regrasp while the object still can (goal draws;
        /// docs/benchmarks/README.md, "Regrasping in goal expansion")
        kWhenHeldFallsShort,
        kAlways,  ///< before every integration, keeping all fingers allowed (Algorithm 3)
    };

    /// A parameter declared to OMPL and the values its setter accepts.
    struct ParameterRange {
        const char* name;             ///< e.g. "goal_bias"
        NumericRange range;           ///< what the setter accepts; anything else throws
        const char* rangeSuggestion;  ///< OMPL's "low:step:high" suggestion for tuning tools
    };
    /// The table the setters check (each throws cmgp::Exception outside its row), one row per parameter.
    static const std::vector<ParameterRange>& parameterRanges();

    /// `si` must be over a ManipulationStateSpace and a ContactModeControlSpace; setup() checks.
    explicit ContactModeRRT(const ompl::control::SpaceInformationPtr& si, const std::string& name = "ContactModeRRT");
    ~ContactModeRRT() override;

    /// \brief Grows the tree until a node satisfies the goal or `ptc` holds (polled inside integrations
    /// too). Nothing escapes: an exception is logged with OMPL_ERROR and returned as CRASH.
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    /// Frees the tree and resets every counter and statistic; the parameters stay.
    void clear() override;
    /// \brief Checks the spaces and creates the nearest-neighbour structure.
    /// @throws cmgp::Exception if the spaces are not a ManipulationStateSpace and ContactModeControlSpace
    void setup() override;
    /// \brief The tree (with controls and step counts for an ompl::control::PlannerData; a relocation's
    /// state is a vertex too) and the properties "tree nodes", "path nodes", "path contact modes", "relocations".
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// `goal_bias`: the probability in [0, 1] of drawing the goal as the target.
    void setGoalBias(double goalBias);
    /// See setGoalBias().
    double getGoalBias() const { return goalBias_; }
    /// `rotation_weight`: w_r [m/rad] > 0 in the tree's metric |dp| + w_r |dtheta|; set it on an empty tree.
    void setRotationWeight(double rotationWeight);
    /// w_r [m/rad].
    double getRotationWeight() const { return rotationWeight_; }
    /// `relocation_attempts`: finger relocations tried per mode when the fingers cannot move the object.
    void setRelocationAttempts(unsigned int attempts);
    /// See setRelocationAttempts().
    unsigned int getRelocationAttempts() const { return relocationAttempts_; }
    /// `stability_margin_threshold` [N, scaled wrench]: an edge's least stability margin; < 0: none.
    void setStabilityMarginThreshold(double threshold);
    /// See setStabilityMarginThreshold().
    double getStabilityMarginThreshold() const { return stabilityMarginThreshold_; }
    /// `duplicate_distance` [l]: no new node within this (eq. 8 metric) of one with the same fingers; scales with l.
    void setDuplicateDistance(double distance);
    /// [l].
    double getDuplicateDistance() const { return duplicateDistance_; }
    /// `grasp_candidates`: relocated grasps integrated, the nearest-ending kept (ModeGuidedExtension::Settings).
    void setGraspCandidates(unsigned int candidates);
    /// See setGraspCandidates().
    unsigned int getGraspCandidates() const { return graspCandidates_; }

    // The counters are safe to read while solve() runs.

    /// Including the start.
    std::size_t treeNodes() const { return treeNodes_.load(); }
    /// Since the last clear().
    std::size_t iterations() const { return iterations_.load(); }
    /// Relocated candidates integrated (ContactModePlannerStatistics::relocations).
    std::size_t relocations() const;
    /// In all FORWARD-INTEGRATE calls.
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
        /// A relocation's state, the first half of its child's edge: not counted, grown or a nearest neighbour.
        bool intermediate{false};
        std::optional<std::vector<Contact>> contacts_W;  ///< environment contacts (lazily)
        std::optional<std::vector<EnumeratedMode>> modes;  ///< their modes (lazily)
    };

    /// One iteration of Algorithm 2: pick a target and the nodes to grow, and grow them.
    virtual void iterate(const ompl::base::PlannerTerminationCondition& ptc);

    /// \brief Grows `node` toward `target` under every mode of its contacts (computed once per node),
    /// relocating as `relocation` says; false once a node satisfies the goal.
    bool growNode(Motion* node, const Pose2& target, Relocation relocation,
                  const ompl::base::PlannerTerminationCondition& ptc);

    /// X_WO with x, y, theta uniform in the problem's bounds.
    Pose2 sampleTargetPose();
    /// A ManipulationGoal's pose with its unconstrained axes from `node`, else one goal sample's pose.
    Pose2 goalTargetFor(const Motion& node) const;

    std::vector<std::unique_ptr<Motion>> motions_;  ///< every node, in insertion order
    std::atomic<std::size_t> iterations_{0};  ///< iterations since the last clear()
    ompl::RNG rng_;                 ///< the planner's random numbers (seeded through ompl::RNG)
    const ManipulationStateSpace* space_{nullptr};  ///< the state space, set by setup()

private:
    Motion* addMotion(Motion* parent, const ompl::base::State* state, ContactModeControlSpace::Kind kind,
                      unsigned int steps);
    const std::vector<EnumeratedMode>& modesOf(Motion* node);
    bool isDuplicate(const Pose2& pose, const ompl::base::State* state) const;
    /// The node reached, or null when its end duplicates a node.
    Motion* addEdge(Motion* node, const ExtensionEdge& edge);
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
/// The probabilistically complete Algorithm 3 (docs/mechanics.md section 9; Cheng et al., ICRA 2021):
/// each iteration grows every node toward one target, relocating (possibly keeping all fingers) before
/// every integration. Slower than ContactModeRRT; for completeness tests and small problems.
class ContactModeTree : public ContactModeRRT {
public:
    /// Named "ContactModeTree"; `si` as for ContactModeRRT.
    explicit ContactModeTree(const ompl::control::SpaceInformationPtr& si);

protected:
    /// Every node present at the start grown toward one target (the goal with probability goal_bias).
    void iterate(const ompl::base::PlannerTerminationCondition& ptc) override;
};

}  // namespace cmgp
