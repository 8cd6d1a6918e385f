#include "cmgp/render/SvgRenderer.h"

#include <algorithm>
#include <sstream>

#include "internal/SvgScene.h"

namespace cmgp {

namespace {

// Printed width of the figure [mm] (about a paper's text width); the height follows the aspect ratio.
constexpr double kFigureWidthMm = 160.0;

std::vector<ContactState> envModes(const PlanStep& step) {
    std::vector<ContactState> modes;
    for (const PlanContact& contact : step.envContacts) modes.push_back(contact.mode);
    return modes;
}

}  // namespace

std::vector<std::size_t> planKeySteps(const Plan& plan) {
    std::vector<std::size_t> keys;
    const std::size_t n = plan.steps.size();
    for (std::size_t k = 0; k < n; ++k) {
        const bool first = k == 0;
        const bool last = k + 1 == n;
        const bool relocation = plan.steps[k].event == PlanEvent::kRelocate;
        const bool modeChange = !first && envModes(plan.steps[k]) != envModes(plan.steps[k - 1]);
        if (first || last || relocation || modeChange) keys.push_back(k);
    }
    return keys;
}

std::string renderSvg(const Problem& problem, const Plan* plan, const PlanningTree* tree) {
    internal::validateRenderInputs(plan, tree);
    const internal::SvgScene scene(problem, plan, tree);
    const internal::SceneBox& box = scene.box();
    const double width = box.width() + scene.legendWidth();
    const double height = std::max(box.height(), scene.legendHeight());

    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" viewBox=\""
        << scene.viewBox(scene.legendWidth(), scene.legendHeight()) << "\" width=\"" << kFigureWidthMm
        << "mm\" height=\"" << scene.number(kFigureWidthMm * height / width) << "mm\">\n"
        << "<title>" << internal::xmlEscape("cmgp: " + problem.name) << "</title>\n"
        << "<rect class=\"background\" x=\"" << scene.number(box.min.x()) << "\" y=\"" << scene.number(-box.max.y())
        << "\" width=\"" << scene.number(width) << "\" height=\"" << scene.number(height)
        << "\" fill=\"#ffffff\"/>\n"
        // The scene is clipped to its box so that the environment does not run under the legend.
        << "<defs><clipPath id=\"scene-clip\"><rect x=\"" << scene.number(box.min.x()) << "\" y=\""
        << scene.number(box.min.y()) << "\" width=\"" << scene.number(box.width()) << "\" height=\""
        << scene.number(box.height()) << "\"/></clipPath></defs>\n"
        << "<g id=\"scene\" transform=\"scale(1,-1)\" clip-path=\"url(#scene-clip)\">\n";
    scene.writeEnvironment(out);
    scene.writeWorkspaces(out);
    scene.writeGoalRegion(out);
    scene.writeTree(out, "");
    scene.writeCenterPath(out);
    scene.writeStartAndGoal(out);
    scene.writeKeySteps(out);
    scene.writeViolations(out);
    out << "</g>\n";
    scene.writeLegend(out);
    out << "</svg>\n";
    return out.str();
}

}  // namespace cmgp
