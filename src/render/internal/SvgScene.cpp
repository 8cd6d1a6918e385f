#include "SvgScene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <sstream>

#include "cmgp/common/Exception.h"
#include "cmgp/common/PlanTolerances.h"
#include "cmgp/geometry/Polygon.h"
#include "cmgp/render/SvgRenderer.h"

namespace cmgp::internal {

namespace {

// The environment is shown within the sampling bounds grown by this fraction of the object's size.
constexpr double kEnvironmentReachFraction = 0.5;
// Margin around the fitted box, as a fraction of its larger side.
constexpr double kMarginFraction = 0.05;
// Coordinates are printed to this fraction of the scene size.
constexpr double kResolutionFraction = 1e-5;
constexpr int kMaxDecimals = 12;
// Drawing sizes as fractions of the scene size.
constexpr double kKeyStrokeFraction = 0.004;
constexpr double kFaintStrokeFraction = 0.0025;
constexpr double kThinStrokeFraction = 0.002;
constexpr double kFontFraction = 0.028;
constexpr double kContactRadiusFraction = 0.008;
constexpr double kMinFingerRadiusFraction = 0.006;
constexpr double kArrowHalfWidthFraction = 0.003;
constexpr double kDashFraction = 0.015;
// A contact normal is drawn this long, as a fraction of the object's characteristic length.
constexpr double kNormalLengthFraction = 0.35;
// Orientation markers, as a fraction of the object's characteristic length.
constexpr double kOrientationLengthFraction = 0.5;
// Forces below this fraction of the weight are not drawn.
constexpr double kMinDrawnForceFraction = 1e-3;
// Arrow heads: width as a multiple of the shaft's, length as a multiple of the head's half width,
// at most this fraction of the arrow.
constexpr double kArrowHeadWidthFactor = 3.0;
constexpr double kArrowHeadLengthFactor = 2.5;
constexpr double kMaxArrowHeadFraction = 0.5;
// Opacities.
constexpr double kStartFillOpacity = 0.25;
constexpr double kGoalRegionOpacity = 0.08;
constexpr double kPoseFillOpacity = 0.15;
constexpr double kTreeOpacity = 0.35;
constexpr double kPathOpacity = 0.8;
constexpr double kFingerOpacity = 0.85;
// A violating step's outline: as wide as a key step's, slightly transparent so that many
// overlapping ones do not hide the plan.
constexpr double kViolationOpacity = 0.7;
// Two finger points are the same finger placement within this distance [m].
constexpr double kSameFingerTolerance = 1e-9;
// Legend layout, in font sizes.
constexpr double kLegendGapFonts = 1.0;
constexpr double kLegendMinWidthFonts = 12.0;
// Estimated advance of one character of a sans-serif font (bold for the title), in font sizes.
constexpr double kCharWidthFonts = 0.6;
constexpr double kBoldCharWidthFonts = 0.66;
constexpr double kLegendRowFonts = 1.5;
constexpr double kLegendTitleRowFonts = 1.4;
constexpr double kLegendSymbolFonts = 2.0;
constexpr double kLegendTextOffsetFonts = 2.6;
constexpr double kTextBaselineFonts = 0.35;
// Significant digits of the force scale in the legend ("largest force 16.8 N = 1.41 m").
constexpr int kLegendSignificantDigits = 3;

// `value` (> 0) with kLegendSignificantDigits significant digits and no exponent ("1000", "16.8").
std::string legendNumber(double value) {
    const int magnitude = value > 0.0 ? static_cast<int>(std::floor(std::log10(value))) : 0;
    std::ostringstream out;
    out << std::fixed << std::setprecision(std::max(0, kLegendSignificantDigits - 1 - magnitude)) << value;
    return out.str();
}

void include(SceneBox& box, const Vector2& p) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
}

bool finite(const Vector2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
bool finite(const Pose2& X) { return finite(X.translation) && std::isfinite(X.theta); }

std::string stepField(std::size_t k, const std::string& field) {
    return "plan: steps[" + std::to_string(k) + "]." + field + ": not a finite number";
}

}  // namespace

const char* modeColor(ContactState state) {
    switch (state) {
        case ContactState::kFixed:
            return "#0072b2";
        case ContactState::kLeftSlide:
            return "#e69f00";
        case ContactState::kRightSlide:
            return "#cc79a7";
        case ContactState::kSeparate:
            return "#999999";
    }
    return "#000000";
}

const std::vector<ContactState>& legendModes() {
    static const std::vector<ContactState> modes{ContactState::kFixed, ContactState::kLeftSlide,
                                                 ContactState::kRightSlide, ContactState::kSeparate};
    return modes;
}

std::string xmlEscape(const std::string& text) {
    std::string result;
    result.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&':
                result += "&amp;";
                break;
            case '<':
                result += "&lt;";
                break;
            case '>':
                result += "&gt;";
                break;
            case '"':
                result += "&quot;";
                break;
            case '\'':
                result += "&apos;";
                break;
            default:
                result += c;
        }
    }
    return result;
}

void validateRenderInputs(const Plan* plan, const PlanningTree* tree) {
    if (plan != nullptr) {
        for (std::size_t k = 0; k < plan->steps.size(); ++k) {
            const PlanStep& step = plan->steps[k];
            CMGP_THROW_UNLESS(finite(step.pose), stepField(k, "pose"));
            for (std::size_t i = 0; i < step.fingers.size(); ++i) {
                CMGP_THROW_UNLESS(!step.fingers[i] || finite(*step.fingers[i]),
                                  stepField(k, "fingers[" + std::to_string(i) + "]"));
            }
            for (std::size_t i = 0; i < step.fingerForces.size(); ++i) {
                CMGP_THROW_UNLESS(!step.fingerForces[i] || finite(*step.fingerForces[i]),
                                  stepField(k, "finger_forces[" + std::to_string(i) + "]"));
            }
            for (std::size_t j = 0; j < step.envContacts.size(); ++j) {
                const PlanContact& contact = step.envContacts[j];
                const std::string field = "env_contacts[" + std::to_string(j) + "]";
                CMGP_THROW_UNLESS(finite(contact.point) && finite(contact.normal), stepField(k, field));
                CMGP_THROW_UNLESS(!contact.force || finite(*contact.force), stepField(k, field + ".force"));
            }
        }
    }
    if (tree != nullptr) {
        for (std::size_t i = 0; i < tree->nodes.size(); ++i) {
            CMGP_THROW_UNLESS(finite(tree->nodes[i]), "tree: nodes[" << i << "]: not a finite number");
        }
        for (std::size_t e = 0; e < tree->edges.size(); ++e) {
            const auto& [parent, child] = tree->edges[e];
            CMGP_THROW_UNLESS(
                parent < tree->nodes.size() && child < tree->nodes.size(),
                "tree: edges[" << e << "]: node index out of range (the tree has " << tree->nodes.size() << " nodes)");
        }
    }
}

SvgScene::SvgScene(const Problem& problem, const Plan* plan, const PlanningTree* tree)
    : problem_(&problem), plan_(plan), tree_(tree) {
    if (plan_ != nullptr) keySteps_ = planKeySteps(*plan_);
    if (plan_ != nullptr && plan_->verdict) {
        for (const PlanVerdictViolation& violation : plan_->verdict->violations) {
            if (violation.step < plan_->steps.size()) violatingSteps_.push_back(violation.step);
        }
        std::sort(violatingSteps_.begin(), violatingSteps_.end());
        violatingSteps_.erase(std::unique(violatingSteps_.begin(), violatingSteps_.end()), violatingSteps_.end());
    }
    std::vector<Polygon> pieces;
    for (const Obstacle& obstacle : problem.environment) pieces.push_back(obstacle.polygon);
    if (!pieces.empty()) environmentOutlines_ = unionRings(pieces);
    fitBox();
}

void SvgScene::fitBox() {
    const Problem& problem = *problem_;
    const double length = problem.characteristicLength();
    // The weight, or the plan's largest force if larger, is drawn one characteristic length long,
    // so that no arrow (a pinch of many times the weight, say) is longer than the object is large.
    sizes_.forceReference = std::max(problem.weight(), largestForce());
    sizes_.forceScale = sizes_.forceReference > 0.0 ? length / sizes_.forceReference : 0.0;
    sizes_.normalLength = kNormalLengthFraction * length;
    sizes_.orientationLength = kOrientationLengthFraction * length;
    sizes_.minForce = kMinDrawnForceFraction * sizes_.forceReference;

    SceneBox box;
    box.min.setConstant(std::numeric_limits<double>::infinity());
    box.max.setConstant(-std::numeric_limits<double>::infinity());
    const auto includePose = [&](const Pose2& X_WO) {
        for (const Vector2& v : problem.objectOutline.vertices()) include(box, X_WO.transformPoint(v));
    };
    includePose(problem.start);
    includePose(problem.goal.pose);
    const auto& tolerance = problem.goal.tolerance;
    if (tolerance[0] && tolerance[1]) {
        const Vector2 radii(*tolerance[0], *tolerance[1]);
        include(box, problem.goal.pose.translation - radii);
        include(box, problem.goal.pose.translation + radii);
    }
    for (const Box2& workspace : problem.fingerWorkspaces) {
        include(box, workspace.min);
        include(box, workspace.max);
    }
    if (tree_ != nullptr) {
        for (const Pose2& node : tree_->nodes) include(box, node.translation);
    }
    if (plan_ != nullptr) {
        const Vector2 fingerExtent = Vector2::Constant(problem.fingerRadius);
        for (std::size_t k = 0; k < plan_->steps.size(); ++k) {
            const PlanStep& step = plan_->steps[k];
            includePose(step.pose);
            for (std::size_t i = 0; i < step.fingers.size(); ++i) {
                if (const auto p = fingerPoint(k, i)) {
                    include(box, *p - fingerExtent);
                    include(box, *p + fingerExtent);
                }
            }
            for (const PlanContact& contact : step.envContacts) include(box, contact.point);
        }
        for (const std::size_t k : keySteps_) {
            const PlanStep& step = plan_->steps[k];
            for (std::size_t j = 0; j < step.envContacts.size(); ++j) {
                const Vector2& p = step.envContacts[j].point;
                include(box, p + sizes_.normalLength * step.envContacts[j].normal);
                if (const auto f = contactForce(k, j)) include(box, p + sizes_.forceScale * *f);
            }
            for (std::size_t i = 0; i < step.fingers.size(); ++i) {
                const auto p = fingerPoint(k, i);
                const auto f = fingerForce(k, i);
                if (p && f && drawable(*f)) {
                    // The drawn finger radius follows from the box; the problem's is its lower bound.
                    const Vector2 v = sizes_.forceScale * *f;
                    include(box, *p - (1.0 + problem.fingerRadius / v.norm()) * v);
                }
            }
        }
    }
    // The environment only where the object can go: the sampling bounds grown by the object's size.
    SceneBox reach;
    const Vector2 grow = Vector2::Constant(kEnvironmentReachFraction * length);
    reach.min = Vector2(problem.bounds[0].first, problem.bounds[1].first) - grow;
    reach.max = Vector2(problem.bounds[0].second, problem.bounds[1].second) + grow;
    for (const Obstacle& obstacle : problem.environment) {
        SceneBox piece;
        piece.min.setConstant(std::numeric_limits<double>::infinity());
        piece.max.setConstant(-std::numeric_limits<double>::infinity());
        for (const Vector2& v : obstacle.polygon) include(piece, v);
        const Vector2 lower = piece.min.cwiseMax(reach.min);
        const Vector2 upper = piece.max.cwiseMin(reach.max);
        if ((lower.array() <= upper.array()).all()) {
            include(box, lower);
            include(box, upper);
        }
    }

    const double size = std::max({box.width(), box.height(), length});
    const Vector2 margin = Vector2::Constant(kMarginFraction * size);
    box.min -= margin;
    box.max += margin;
    box_ = box;

    const double s = std::max(box.width(), box.height());
    sizes_.sceneSize = s;
    sizes_.keyStroke = kKeyStrokeFraction * s;
    sizes_.faintStroke = kFaintStrokeFraction * s;
    sizes_.thinStroke = kThinStrokeFraction * s;
    sizes_.font = kFontFraction * s;
    sizes_.contactRadius = kContactRadiusFraction * s;
    sizes_.fingerRadius = std::max(problem.fingerRadius, kMinFingerRadiusFraction * s);
    sizes_.arrowHalfWidth = kArrowHalfWidthFraction * s;
    sizes_.dash = kDashFraction * s;
    sizes_.decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(s * kResolutionFraction))), 0, kMaxDecimals);
}

std::string SvgScene::number(double value) const {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*f", sizes_.decimals, value);
    std::string text(buffer);
    if (text.find('.') != std::string::npos) {
        while (text.back() == '0') text.pop_back();
        if (text.back() == '.') text.pop_back();
    }
    if (text == "-0") text = "0";
    return text;
}

std::string SvgScene::points(const Polygon& polygon) const {
    std::string text;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        if (i > 0) text += ' ';
        text += number(polygon[i].x()) + "," + number(polygon[i].y());
    }
    return text;
}

std::string SvgScene::viewBox(double extraWidth, double minHeight) const {
    return number(box_.min.x()) + " " + number(-box_.max.y()) + " " + number(box_.width() + extraWidth) + " " +
           number(std::max(box_.height(), minHeight));
}

std::optional<Vector2> SvgScene::fingerPoint(std::size_t k, std::size_t i) const {
    const PlanStep& step = plan_->steps[k];
    if (i >= step.fingers.size() || !step.fingers[i]) return std::nullopt;
    return step.pose.transformPoint(*step.fingers[i]);
}

Vector2 SvgScene::outlineNormal(const Vector2& p_O) const {
    const Outline& outline = problem_->objectOutline;
    return outline.at(outline.project(p_O)).inwardNormal;
}

std::string SvgScene::contactObstacle(std::size_t k, std::size_t j) const {
    const PlanContact& contact = plan_->steps[k].envContacts.at(j);
    double bestScore = -std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    const std::vector<Obstacle>& environment = problem_->environment;
    for (std::size_t i = 0; i < environment.size(); ++i) {
        const Polygon& polygon = environment[i].polygon;  // counter-clockwise
        for (std::size_t e = 0; e < polygon.size(); ++e) {
            const Vector2& a = polygon[e];
            const Vector2& b = polygon[(e + 1) % polygon.size()];
            const double distance = distanceToSegment(contact.point, a, b);
            if (distance > kPlanPairingBand) continue;
            const Vector2 outward = Vector2(b.y() - a.y(), a.x() - b.x()).normalized();
            // Alignment in [-1, 1] first; the distance, a fraction of the band, breaks near-ties.
            const double score = outward.dot(contact.normal) - distance / kPlanPairingBand;
            if (score > bestScore) {
                bestScore = score;
                best = i;
            }
        }
    }
    if (bestScore == -std::numeric_limits<double>::infinity()) return "";
    return environment[best].name.empty() ? "environment[" + std::to_string(best) + "]" : environment[best].name;
}

std::vector<bool> SvgScene::newFingers(std::size_t k) const {
    const PlanStep& step = plan_->steps[k];
    std::vector<bool> changed(step.fingers.size(), false);
    if (step.event != PlanEvent::kRelocate || k == 0) return changed;
    const PlanStep& previous = plan_->steps[k - 1];
    for (std::size_t i = 0; i < step.fingers.size(); ++i) {
        const auto& now = step.fingers[i];
        const std::optional<Vector2> before = i < previous.fingers.size() ? previous.fingers[i] : std::nullopt;
        changed[i] = now && (!before || (*now - *before).norm() > kSameFingerTolerance);
    }
    return changed;
}

std::optional<Vector2> SvgScene::fingerForce(std::size_t k, std::size_t i) const {
    const PlanStep& step = plan_->steps[k];
    if (i >= step.fingers.size() || !step.fingers[i] || i >= step.fingerForces.size() || !step.fingerForces[i]) {
        return std::nullopt;
    }
    const Vector2 n_O = outlineNormal(*step.fingers[i]);
    const Vector2& f = *step.fingerForces[i];
    return step.pose.rotateVector(f.x() * n_O + f.y() * contactTangent(n_O));
}

std::optional<Vector2> SvgScene::contactForce(std::size_t k, std::size_t j) const {
    const PlanContact& contact = plan_->steps[k].envContacts[j];
    if (!contact.force) return std::nullopt;
    return contact.force->x() * contact.normal + contact.force->y() * contactTangent(contact.normal);
}

double SvgScene::largestForce() const {
    double largest = 0.0;
    if (plan_ == nullptr) return largest;
    for (std::size_t k = 0; k < plan_->steps.size(); ++k) {
        for (std::size_t j = 0; j < plan_->steps[k].envContacts.size(); ++j) {
            if (const auto f = contactForce(k, j)) largest = std::max(largest, f->norm());
        }
        for (std::size_t i = 0; i < plan_->steps[k].fingers.size(); ++i) {
            if (const auto f = fingerForce(k, i)) largest = std::max(largest, f->norm());
        }
    }
    return largest;
}

const char* SvgScene::forceReferenceName() const {
    return sizes_.forceReference > problem_->weight() ? "largest force" : "weight";
}

bool SvgScene::drawable(const Vector2& force) const {
    return sizes_.forceScale > 0.0 && force.norm() >= sizes_.minForce;
}

Vector2 SvgScene::fingerArrowTip(const Vector2& finger, const Vector2& vector) const {
    return finger - sizes_.fingerRadius * vector.normalized();
}

Polygon SvgScene::arrow(const Vector2& tail, const Vector2& vector) const {
    const double length = vector.norm();
    const Vector2 d = vector / length;
    const Vector2 e = perpendicular(d);
    const double w = sizes_.arrowHalfWidth;
    const double headWidth = kArrowHeadWidthFactor * w;
    const double headLength = std::min(kArrowHeadLengthFactor * headWidth, kMaxArrowHeadFraction * length);
    const Vector2 tip = tail + vector;
    const Vector2 base = tip - headLength * d;
    return {tail + w * e, base + w * e, base + headWidth * e, tip, base - headWidth * e, base - w * e, tail - w * e};
}

void SvgScene::writeEnvironment(std::ostream& out) const {
    // Each obstacle is also stroked in its fill colour: where obstacles meet, anti-aliasing would
    // otherwise leave a light seam between two half-covered pixel rows (the merged outline drawn
    // over them covers the stroke's outer half on the boundary).
    out << "<g id=\"environment\">\n";
    for (const Obstacle& obstacle : problem_->environment) {
        out << "<polygon class=\"environment\" data-name=\"" << xmlEscape(obstacle.name) << "\" points=\""
            << points(obstacle.polygon) << "\" fill=\"" << kEnvironmentFill << "\" stroke=\"" << kEnvironmentFill
            << "\" stroke-width=\"" << number(sizes_.thinStroke) << "\" stroke-linejoin=\"round\"/>\n";
    }
    if (!environmentOutlines_.empty()) {
        out << "<path class=\"environment-outline\" d=\"";
        for (const Polygon& ring : environmentOutlines_) {
            for (std::size_t i = 0; i < ring.size(); ++i) {
                out << (i == 0 ? "M" : " L") << number(ring[i].x()) << " " << number(ring[i].y());
            }
            out << " Z ";
        }
        out << "\" fill=\"none\" stroke=\"" << kEnvironmentStroke << "\" stroke-width=\"" << number(sizes_.thinStroke)
            << "\" stroke-linejoin=\"round\"/>\n";
    }
    out << "</g>\n";
}

void SvgScene::writeWorkspaces(std::ostream& out) const {
    for (std::size_t i = 0; i < problem_->fingerWorkspaces.size(); ++i) {
        const Box2& workspace = problem_->fingerWorkspaces[i];
        out << "<rect class=\"workspace\" data-finger=\"" << i << "\" x=\"" << number(workspace.min.x()) << "\" y=\""
            << number(workspace.min.y()) << "\" width=\"" << number(workspace.max.x() - workspace.min.x())
            << "\" height=\"" << number(workspace.max.y() - workspace.min.y()) << "\" fill=\"none\" stroke=\""
            << kWorkspaceColor << "\" stroke-width=\"" << number(sizes_.thinStroke) << "\" stroke-dasharray=\""
            << number(sizes_.dash) << "\"/>\n";
    }
}

void SvgScene::writeGoalRegion(std::ostream& out) const {
    const auto& tolerance = problem_->goal.tolerance;
    if (!tolerance[0] || !tolerance[1]) return;
    const Vector2& c = problem_->goal.pose.translation;
    out << "<ellipse class=\"goal-region\" cx=\"" << number(c.x()) << "\" cy=\"" << number(c.y()) << "\" rx=\""
        << number(*tolerance[0]) << "\" ry=\"" << number(*tolerance[1]) << "\" fill=\"" << kGoalColor
        << "\" fill-opacity=\"" << kGoalRegionOpacity << "\" stroke=\"" << kGoalColor << "\" stroke-width=\""
        << number(sizes_.thinStroke) << "\" stroke-dasharray=\"" << number(sizes_.dash) << "\"/>\n";
}

void SvgScene::writeTree(std::ostream& out, const std::string& extraAttributes) const {
    if (tree_ == nullptr || tree_->edges.empty()) return;
    out << "<path class=\"tree\"" << extraAttributes << " d=\"";
    for (const auto& [parent, child] : tree_->edges) {
        const Vector2& a = tree_->nodes[parent].translation;
        const Vector2& b = tree_->nodes[child].translation;
        out << "M" << number(a.x()) << " " << number(a.y()) << " L" << number(b.x()) << " " << number(b.y()) << " ";
    }
    out << "\" fill=\"none\" stroke=\"" << kTreeColor << "\" stroke-opacity=\"" << kTreeOpacity << "\" stroke-width=\""
        << number(sizes_.thinStroke) << "\"/>\n";
}

void SvgScene::writeCenterPath(std::ostream& out) const {
    if (plan_ == nullptr || plan_->steps.empty()) return;
    Polygon centres;
    for (const PlanStep& step : plan_->steps) centres.push_back(step.pose.translation);
    out << "<polyline class=\"center-path\" points=\"" << points(centres) << "\" fill=\"none\" stroke=\"" << kPathColor
        << "\" stroke-opacity=\"" << kPathOpacity << "\" stroke-width=\"" << number(sizes_.thinStroke)
        << "\" stroke-linejoin=\"round\"/>\n";
}

void SvgScene::writeOutline(std::ostream& out, const Pose2& pose, const std::string& cssClass,
                            const std::string& attributes) const {
    out << "<polygon class=\"" << cssClass << "\"" << attributes << " points=\""
        << points(transformPolygon(problem_->objectOutline.vertices(), pose)) << "\"/>\n";
}

void SvgScene::writeOrientation(std::ostream& out, const Pose2& pose, const char* color) const {
    const Vector2 tip = pose.transformPoint(Vector2(sizes_.orientationLength, 0.0));
    out << "<line class=\"orientation\" x1=\"" << number(pose.translation.x()) << "\" y1=\""
        << number(pose.translation.y()) << "\" x2=\"" << number(tip.x()) << "\" y2=\"" << number(tip.y())
        << "\" stroke=\"" << color << "\" stroke-width=\"" << number(sizes_.keyStroke)
        << "\" stroke-linecap=\"round\"/>\n";
}

void SvgScene::writeStartAndGoal(std::ostream& out) const {
    writeOutline(out, problem_->start, "start",
                 std::string(" fill=\"") + kStartColor + "\" fill-opacity=\"" + number(kStartFillOpacity) +
                     "\" stroke=\"" + kStartColor + "\" stroke-width=\"" + number(sizes_.keyStroke) +
                     "\" stroke-linejoin=\"round\"");
    writeOrientation(out, problem_->start, kStartColor);
    writeOutline(out, problem_->goal.pose, "goal",
                 std::string(" fill=\"none\" stroke=\"") + kGoalColor + "\" stroke-width=\"" +
                     number(sizes_.keyStroke) + "\" stroke-dasharray=\"" + number(sizes_.dash) +
                     "\" stroke-linejoin=\"round\"");
    writeOrientation(out, problem_->goal.pose, kGoalColor);
}

void SvgScene::writeKeySteps(std::ostream& out) const {
    if (keySteps_.empty()) return;
    out << "<g id=\"key-steps\">\n";
    for (const std::size_t k : keySteps_) {
        const PlanStep& step = plan_->steps[k];
        out << "<g class=\"key-step\" data-step=\"" << k << "\" data-event=\"" << planEventName(step.event) << "\">\n";
        writeOutline(out, step.pose, "key-pose",
                     std::string(" fill=\"") + kPoseFill + "\" fill-opacity=\"" + number(kPoseFillOpacity) +
                         "\" stroke=\"" + kPoseColor + "\" stroke-width=\"" + number(sizes_.keyStroke) +
                         "\" stroke-linejoin=\"round\"");
        writeOrientation(out, step.pose, kPoseColor);
        for (std::size_t j = 0; j < step.envContacts.size(); ++j) {
            const auto f = contactForce(k, j);
            if (f && drawable(*f)) {
                out << "<polygon class=\"force env-force\" points=\""
                    << points(arrow(step.envContacts[j].point, sizes_.forceScale * *f)) << "\" fill=\""
                    << kEnvForceColor << "\" stroke=\"none\"/>\n";
            }
        }
        for (std::size_t i = 0; i < step.fingers.size(); ++i) {
            const auto p = fingerPoint(k, i);
            const auto f = fingerForce(k, i);
            if (p && f && drawable(*f)) {
                const Vector2 v = sizes_.forceScale * *f;
                out << "<polygon class=\"force finger-force\" points=\"" << points(arrow(fingerArrowTip(*p, v) - v, v))
                    << "\" fill=\""
                    << kFingerForceColor << "\" stroke=\"none\"/>\n";
            }
        }
        for (const PlanContact& contact : step.envContacts) {
            const Vector2 end = contact.point + sizes_.normalLength * contact.normal;
            out << "<line class=\"normal\" x1=\"" << number(contact.point.x()) << "\" y1=\""
                << number(contact.point.y()) << "\" x2=\"" << number(end.x()) << "\" y2=\"" << number(end.y())
                << "\" stroke=\"" << kNormalColor << "\" stroke-width=\"" << number(sizes_.thinStroke) << "\"/>\n";
        }
        for (const PlanContact& contact : step.envContacts) {
            out << "<circle class=\"env-contact " << contactStateName(contact.mode) << "\" cx=\""
                << number(contact.point.x()) << "\" cy=\"" << number(contact.point.y()) << "\" r=\""
                << number(sizes_.contactRadius) << "\" fill=\"" << modeColor(contact.mode) << "\"/>\n";
        }
        const std::vector<bool> changed = newFingers(k);
        for (std::size_t i = 0; i < step.fingers.size(); ++i) {
            if (const auto p = fingerPoint(k, i)) {
                out << "<circle class=\"finger" << (changed[i] ? " new" : "") << "\" data-finger=\"" << i << "\" cx=\""
                    << number(p->x()) << "\" cy=\"" << number(p->y()) << "\" r=\"" << number(sizes_.fingerRadius)
                    << "\" fill=\"" << (changed[i] ? kNewFingerColor : kFingerColor) << "\" fill-opacity=\""
                    << number(kFingerOpacity) << "\"/>\n";
            }
        }
        out << "</g>\n";
    }
    out << "</g>\n";
}

void SvgScene::writeViolations(std::ostream& out) const {
    if (violatingSteps_.empty()) return;
    out << "<g id=\"violations\" fill=\"none\" stroke=\"" << kViolationColor << "\" stroke-opacity=\""
        << number(kViolationOpacity) << "\" stroke-width=\"" << number(sizes_.keyStroke)
        << "\" stroke-linejoin=\"round\">\n";
    for (const std::size_t k : violatingSteps_) {
        std::string rules;
        std::string title = "step " + std::to_string(k);
        for (const PlanVerdictViolation& violation : plan_->verdict->violations) {
            if (violation.step != k) continue;
            rules += (rules.empty() ? "" : " ") + violation.rule;
            title += "\n" + violation.rule + ": " + violation.what;
        }
        out << "<polygon class=\"violation\" data-step=\"" << k << "\" data-rules=\"" << xmlEscape(rules)
            << "\" points=\"" << points(transformPolygon(problem_->objectOutline.vertices(), plan_->steps[k].pose))
            << "\"><title>" << xmlEscape(title) << "</title></polygon>\n";
    }
    out << "</g>\n";
}

std::vector<std::string> SvgScene::legendTitle() const {
    std::vector<std::string> lines{problem_->name};
    if (plan_ == nullptr) {
        lines.emplace_back("scene only");
    } else {
        std::ostringstream line;
        line << plan_->steps.size() << " steps, " << (plan_->solved ? "solved" : "not solved");
        if (!plan_->planner.name.empty()) line << " (" << plan_->planner.name << ")";
        lines.push_back(line.str());
        if (plan_->verdict) {
            const std::size_t count = plan_->verdict->violations.size();
            lines.push_back(count == 0 ? std::string("valid")
                                       : "invalid: " + std::to_string(count) + " violations at " +
                                             std::to_string(violatingSteps_.size()) + " steps");
        }
    }
    return lines;
}

std::vector<SvgScene::LegendEntry> SvgScene::legendEntries() const {
    const double f = sizes_.font;
    const double symbolWidth = kLegendSymbolFonts * f;
    const std::string stroke = number(sizes_.thinStroke);
    const std::string dash = number(sizes_.dash);
    const auto rect = [&](const std::string& style) {
        return "<rect x=\"0\" y=\"" + number(-0.4 * f) + "\" width=\"" + number(symbolWidth) + "\" height=\"" +
               number(0.8 * f) + "\" " + style + "/>";
    };
    const auto line = [&](const std::string& color, const std::string& extra) {
        return "<line x1=\"0\" y1=\"0\" x2=\"" + number(symbolWidth) + "\" y2=\"0\" stroke=\"" + color +
               "\" stroke-width=\"" + stroke + "\"" + extra + "/>";
    };
    const auto dot = [&](const std::string& color, double radius) {
        return "<circle cx=\"" + number(f) + "\" cy=\"0\" r=\"" + number(radius) + "\" fill=\"" + color + "\"/>";
    };
    const auto arrowSymbol = [&](const std::string& color) {
        return "<polygon points=\"" + points(arrow(Vector2::Zero(), Vector2(symbolWidth, 0.0))) + "\" fill=\"" + color +
               "\"/>";
    };

    std::vector<LegendEntry> entries;
    entries.push_back({rect(std::string("fill=\"") + kEnvironmentFill + "\" stroke=\"" + kEnvironmentStroke +
                            "\" stroke-width=\"" + stroke + "\""),
                       "environment"});
    entries.push_back({rect(std::string("fill=\"") + kStartColor + "\" fill-opacity=\"" + number(kStartFillOpacity) +
                            "\" stroke=\"" + kStartColor + "\" stroke-width=\"" + stroke + "\""),
                       "start"});
    entries.push_back({rect(std::string("fill=\"none\" stroke=\"") + kGoalColor + "\" stroke-width=\"" + stroke +
                            "\" stroke-dasharray=\"" + number(0.3 * f) + "\""),
                       "goal"});
    const auto& tolerance = problem_->goal.tolerance;
    if (tolerance[0] && tolerance[1]) {
        entries.push_back({"<ellipse cx=\"" + number(f) + "\" cy=\"0\" rx=\"" + number(f) + "\" ry=\"" +
                               number(0.4 * f) + "\" fill=\"" + kGoalColor + "\" fill-opacity=\"" +
                               number(kGoalRegionOpacity) + "\" stroke=\"" + kGoalColor + "\" stroke-width=\"" +
                               stroke + "\"/>",
                           "goal region (x, y)"});
    }
    if (!problem_->fingerWorkspaces.empty()) {
        entries.push_back({rect(std::string("fill=\"none\" stroke=\"") + kWorkspaceColor + "\" stroke-width=\"" +
                                stroke + "\" stroke-dasharray=\"" + number(0.3 * f) + "\""),
                           "finger workspace"});
    }
    if (tree_ != nullptr && !tree_->edges.empty()) entries.push_back({line(kTreeColor, ""), "planning tree"});
    if (plan_ != nullptr && !plan_->steps.empty()) {
        entries.push_back({rect(std::string("fill=\"") + kPoseFill + "\" fill-opacity=\"" + number(kPoseFillOpacity) +
                                "\" stroke=\"" + kPoseColor + "\" stroke-width=\"" + stroke + "\""),
                           "node / relocation pose"});
        entries.push_back({line(kPathColor, ""), "path of the centre"});
        entries.push_back({dot(kFingerColor, 0.3 * f), "finger"});
        entries.push_back({dot(kNewFingerColor, 0.3 * f), "relocated finger"});
        for (const ContactState mode : legendModes()) {
            entries.push_back({dot(modeColor(mode), 0.25 * f), std::string("contact: ") + contactStateName(mode)});
        }
        entries.push_back({"<line x1=\"" + number(f) + "\" y1=\"" + number(0.4 * f) + "\" x2=\"" + number(f) +
                               "\" y2=\"" + number(-0.4 * f) + "\" stroke=\"" + kNormalColor + "\" stroke-width=\"" +
                               stroke + "\"/>",
                           "contact normal"});
        if (!violatingSteps_.empty()) {
            entries.push_back({rect(std::string("fill=\"none\" stroke=\"") + kViolationColor + "\" stroke-width=\"" +
                                    stroke + "\""),
                               "violates a rule"});
        }
        entries.push_back({arrowSymbol(kEnvForceColor), "environment force"});
        entries.push_back({arrowSymbol(kFingerForceColor), "finger force"});
        std::ostringstream scale;
        scale << forceReferenceName() << " " << legendNumber(sizes_.forceReference) << " N = "
              << legendNumber(problem_->characteristicLength()) << " m";
        entries.push_back({"", scale.str()});
    }
    return entries;
}

double SvgScene::legendWidth() const {
    double widest = kLegendMinWidthFonts;
    for (const std::string& line : legendTitle()) {
        widest = std::max(widest, kBoldCharWidthFonts * static_cast<double>(line.size()));
    }
    for (const LegendEntry& entry : legendEntries()) {
        const double offset = entry.symbol.empty() ? 0.0 : kLegendTextOffsetFonts;
        widest = std::max(widest, offset + kCharWidthFonts * static_cast<double>(entry.label.size()));
    }
    return (kLegendGapFonts + widest) * sizes_.font;
}

double SvgScene::legendHeight() const {
    const double rows = static_cast<double>(legendTitle().size()) * kLegendTitleRowFonts +
                        static_cast<double>(legendEntries().size()) * kLegendRowFonts + 1.0;
    return rows * sizes_.font;
}

void SvgScene::writeLegend(std::ostream& out) const {
    const double f = sizes_.font;
    const double x0 = box_.max.x() + kLegendGapFonts * f;
    double y = -box_.max.y() + f;
    out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << number(f) << "\" fill=\"#222222\">\n";
    bool first = true;
    for (const std::string& line : legendTitle()) {
        out << "<text x=\"" << number(x0) << "\" y=\"" << number(y + kTextBaselineFonts * f) << "\""
            << (first ? " font-weight=\"bold\"" : "") << ">" << xmlEscape(line) << "</text>\n";
        y += kLegendTitleRowFonts * f;
        first = false;
    }
    for (const LegendEntry& entry : legendEntries()) {
        const double centre = y + 0.5 * kLegendRowFonts * f;
        if (!entry.symbol.empty()) {
            out << "<g class=\"legend-symbol\" transform=\"translate(" << number(x0) << "," << number(centre) << ")\">"
                << entry.symbol << "</g>\n";
        }
        out << "<text x=\"" << number(x0 + (entry.symbol.empty() ? 0.0 : kLegendTextOffsetFonts * f)) << "\" y=\""
            << number(centre + kTextBaselineFonts * f) << "\">" << xmlEscape(entry.label) << "</text>\n";
        y += kLegendRowFonts * f;
    }
    out << "</g>\n";
}

}  // namespace cmgp::internal
