#pragma once

// Shared by the SVG and HTML renderers: the fitted view, drawing sizes and colours, fixed-precision
// number formatting, and the SVG elements of the scene and of the plan's key steps. Everything is in
// world coordinates [m]; callers wrap the layers in a `scale(1,-1)` group so +y points up.

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cmgp/common/Types.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/modes/ContactMode.h"
#include "cmgp/domain/PlanningTree.h"

namespace cmgp::internal {

// Colours (CSS hex), shared with the viewer's JavaScript through its embedded data.
constexpr const char* kEnvironmentFill = "#b4b4b4";
constexpr const char* kEnvironmentStroke = "#6e6e6e";
constexpr const char* kWorkspaceColor = "#17becf";
constexpr const char* kStartColor = "#2ca02c";
constexpr const char* kGoalColor = "#d62728";
constexpr const char* kTreeColor = "#6a3d9a";
constexpr const char* kPathColor = "#444444";
constexpr const char* kPoseColor = "#222222";
constexpr const char* kPoseFill = "#9ecae1";
constexpr const char* kFingerColor = "#332288";
constexpr const char* kNewFingerColor = "#d55e00";
constexpr const char* kNormalColor = "#000000";
constexpr const char* kEnvForceColor = "#8c510a";
constexpr const char* kFingerForceColor = "#332288";
constexpr const char* kViolationColor = "#ff0000";

/// Colour of an environment contact drawn in `state` (Okabe-Ito palette).
const char* modeColor(ContactState state);

/// The four contact states in the legend's order: fixed, left-slide, right-slide, separate.
const std::vector<ContactState>& legendModes();

/// Escapes &, <, >, " and ' for XML/HTML text and attribute values.
std::string xmlEscape(const std::string& text);

/// An axis-aligned world box [m].
struct SceneBox {
    Vector2 min{Vector2::Zero()};
    Vector2 max{Vector2::Zero()};
    double width() const { return max.x() - min.x(); }
    double height() const { return max.y() - min.y(); }
};

/// Drawing sizes derived from the scene [m, in world units].
struct DrawingSizes {
    double sceneSize{1.0};       ///< the larger side of the fitted box
    double keyStroke{0.0};       ///< solid outlines
    double faintStroke{0.0};     ///< the viewer's outlines of the key poses
    double thinStroke{0.0};      ///< environment outline, path, normals, tree
    double font{0.0};            ///< legend font size
    double contactRadius{0.0};   ///< environment contact dots
    double fingerRadius{0.0};    ///< finger disks (the problem's radius, or a visible minimum)
    double normalLength{0.0};    ///< drawn length of a contact normal
    double forceScale{0.0};      ///< arrow length per newton [m/N]
    double forceReference{0.0};  ///< the force drawn one characteristic length long [N]
    double orientationLength{0.0};  ///< length of a pose's orientation marker
    double arrowHalfWidth{0.0};  ///< half the width of an arrow's shaft
    double minForce{0.0};        ///< forces below this are not drawn [N]
    double dash{0.0};            ///< dash length of dashed outlines
    int decimals{4};             ///< decimals printed for coordinates
};

/// Checks that every number of the plan and the tree is finite and every edge index exists.
void validateRenderInputs(const Plan* plan, const PlanningTree* tree);

/// The object-environment-finger geometry of one problem (and plan), ready to be written as SVG.
class SvgScene {
public:
    /// Fits the view and the sizes; the inputs must outlive the scene and be valid
    /// (validateRenderInputs()).
    SvgScene(const Problem& problem, const Plan* plan, const PlanningTree* tree);

    const SceneBox& box() const { return box_; }
    const DrawingSizes& sizes() const { return sizes_; }
    const std::vector<std::size_t>& keySteps() const { return keySteps_; }
    /// "weight" when the weight is forceReference, else "largest force".
    const char* forceReferenceName() const;

    /// A coordinate with the scene's fixed number of decimals ("-0" printed as "0").
    std::string number(double value) const;
    /// "x1,y1 x2,y2 ..." for a points attribute.
    std::string points(const Polygon& polygon) const;
    /// The SVG viewBox of the fitted box (in the flipped frame), widened by `extraWidth` on the right
    /// and extended downwards to at least `minHeight`.
    std::string viewBox(double extraWidth, double minHeight) const;

    /// Finger i of step k in the world frame, if touching.
    std::optional<Vector2> fingerPoint(std::size_t k, std::size_t i) const;
    /// The object's inward unit normal at a body-frame point on its outline (body frame).
    Vector2 outlineNormal(const Vector2& p_O) const;
    /// The obstacle environment contact j of step k touches: its name, or `environment[i]` (its
    /// place in the problem file) when it has none. Two contacts at one point (a corner on two
    /// touching obstacles) are told apart by their normals: the obstacle edge within
    /// kPlanPairingBand of the point whose outward normal is nearest the contact normal.
    std::string contactObstacle(std::size_t k, std::size_t j) const;
    /// True for the fingers of a relocate step that differ from the previous step's.
    std::vector<bool> newFingers(std::size_t k) const;
    /// The world-frame force of finger i at step k [N], if given.
    std::optional<Vector2> fingerForce(std::size_t k, std::size_t i) const;
    /// The world-frame force of environment contact j at step k [N], if given.
    std::optional<Vector2> contactForce(std::size_t k, std::size_t j) const;
    /// True when a force is long enough to be drawn.
    bool drawable(const Vector2& force) const;
    /// An arrow outline from `tail` along `vector` [m].
    Polygon arrow(const Vector2& tail, const Vector2& vector) const;
    /// Where a finger force arrow drawn as `vector` [m] ends: on the edge of the finger's disk at
    /// `finger`, so that its head is not hidden under the disk.
    Vector2 fingerArrowTip(const Vector2& finger, const Vector2& vector) const;

    void writeEnvironment(std::ostream& out) const;
    void writeWorkspaces(std::ostream& out) const;
    void writeGoalRegion(std::ostream& out) const;
    void writeTree(std::ostream& out, const std::string& extraAttributes) const;
    void writeCenterPath(std::ostream& out) const;
    void writeStartAndGoal(std::ostream& out) const;
    /// The outline of the object at `pose` with a class and extra attributes.
    void writeOutline(std::ostream& out, const Pose2& pose, const std::string& cssClass,
                      const std::string& attributes) const;
    /// `<line class="orientation">` from the body origin of `pose` along its body x axis, so that
    /// a symmetric object's start, goal and nodes show how it is turned.
    void writeOrientation(std::ostream& out, const Pose2& pose, const char* color) const;
    /// One `<g class="key-step">` per key step: outline, fingers, contacts, normals, force arrows.
    void writeKeySteps(std::ostream& out) const;
    /// The steps of the plan's verdict that break a rule, ascending, without repeats (empty without a
    /// verdict).
    const std::vector<std::size_t>& violatingSteps() const { return violatingSteps_; }
    /// `<g id="violations">`: a red outline (`class="violation"`, `data-step`, `data-rules`, and a
    /// `<title>` with the rules and messages) at every violating step; nothing when there is none.
    void writeViolations(std::ostream& out) const;

    /// Size of the legend column [m] (unflipped SVG coordinates).
    double legendWidth() const;
    double legendHeight() const;
    /// The legend `<g id="legend">`, to the right of the box, outside the flipped group.
    void writeLegend(std::ostream& out) const;

private:
    struct LegendEntry {
        std::string symbol;  // SVG markup at the origin, one font size high
        std::string label;
    };
    std::vector<LegendEntry> legendEntries() const;
    std::vector<std::string> legendTitle() const;
    /// The largest environment or finger force of the plan [N] (0 without a plan or forces).
    double largestForce() const;
    void fitBox();

    const Problem* problem_{nullptr};
    const Plan* plan_{nullptr};
    const PlanningTree* tree_{nullptr};
    std::vector<std::size_t> keySteps_;
    std::vector<std::size_t> violatingSteps_;
    std::vector<Polygon> environmentOutlines_;
    SceneBox box_;
    DrawingSizes sizes_;
};

}  // namespace cmgp::internal
