// `cmgp render PROBLEM.yaml [PLAN.json] --svg FILE.svg | --html FILE.html`: draws the scene (and the
// plan) as an SVG figure and/or an animated, self-contained HTML page.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Command.h"
#include "cmgp/common/Exception.h"
#include "cmgp/io/AtomicFile.h"
#include "cmgp/io/Plan.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/io/Problem.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/render/HtmlRenderer.h"
#include "cmgp/render/SvgRenderer.h"

namespace cmgp::cli {

namespace {

constexpr const char* kRenderHelp =
    "Draws PROBLEM.yaml, and the plan PLAN.json (cmgp-plan/1) when given:\n"
    "  --svg FILE.svg    a static figure in world units: the environment, the start (green) and goal\n"
    "                    (red) poses, and for a plan the object at every node (start, relocations,\n"
    "                    contact-mode changes, the end) with its fingers, contacts and forces, faint\n"
    "                    intermediate poses and the path of the centre, with a legend\n"
    "  --html FILE.html  one self-contained page (no network) that animates the plan: play / pause,\n"
    "                    step, scrub, speed, and a panel with each step's event, pose, contact modes and\n"
    "                    forces; open it with #autoplay to start playing on load\n"
    "At least one of --svg and --html is required; both may be given. Outputs are written atomically\n"
    "and never onto an input file.\n";

namespace fs = std::filesystem;

// True when both paths name the same existing file.
bool sameFile(const std::string& a, const std::string& b) {
    std::error_code error;
    return fs::exists(a, error) && fs::exists(b, error) && fs::equivalent(a, b, error);
}

// Refuses an output that is an input, the other output, or lies in a missing directory.
void checkOutput(const std::string& option, const std::string& path,
                 const std::vector<std::pair<std::string, std::string>>& taken) {
    for (const auto& [what, other] : taken) {
        if (path == other || sameFile(path, other)) {
            throw UsageError(option + ": " + path + " is " + what + "; refusing to overwrite it");
        }
    }
    std::error_code error;
    const fs::path parent = fs::absolute(path, error).parent_path();
    if (!fs::is_directory(parent, error)) {
        throw UsageError(option + ": " + path + ": directory " + parent.string() + " does not exist");
    }
}

int runRender(const std::vector<std::string>& arguments) {
    ArgumentParser parser({"--svg", "--html"}, {});
    parser.parse(arguments, 1, 2);
    const std::string& problemPath = parser.positional()[0];
    const std::optional<std::string> planPath =
        parser.positional().size() > 1 ? std::optional<std::string>(parser.positional()[1]) : std::nullopt;
    const std::optional<std::string> svgPath = parser.value("--svg");
    const std::optional<std::string> htmlPath = parser.value("--html");
    if (!svgPath && !htmlPath) throw UsageError("--svg / --html: give at least one output file (see --help)");

    std::vector<std::pair<std::string, std::string>> taken{{"the problem file", problemPath}};
    if (planPath) taken.emplace_back("the plan file", *planPath);
    if (svgPath) {
        checkOutput("--svg", *svgPath, taken);
        taken.emplace_back("the --svg output", *svgPath);
    }
    if (htmlPath) checkOutput("--html", *htmlPath, taken);

    const Problem problem = loadProblem(problemPath);
    std::optional<Plan> plan;
    if (planPath) {
        plan = readPlan(*planPath);
        CMGP_THROW_UNLESS(plan->problemName == problem.name, *planPath << ": problem: the plan is for problem \""
                                                                       << plan->problemName << "\", but " << problemPath
                                                                       << " is \"" << problem.name << "\"");
    }
    const Plan* drawn = plan ? &*plan : nullptr;
    // Render everything before writing anything, so bad input leaves no file behind.
    std::vector<std::pair<std::string, std::string>> outputs;
    if (svgPath) outputs.emplace_back(*svgPath, renderSvg(problem, drawn));
    if (htmlPath) outputs.emplace_back(*htmlPath, renderHtml(problem, drawn));
    for (const auto& [path, contents] : outputs) writeFileAtomically(path, contents);
    return kSuccess;
}

const CommandRegistration kRenderRegistration{
    Command{"render", "PROBLEM.yaml [PLAN.json] --svg FILE.svg | --html FILE.html", kRenderHelp, &runRender}};

}  // namespace

}  // namespace cmgp::cli
