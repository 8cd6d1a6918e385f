// `cmgp render PROBLEM.yaml [PLAN.json] [--tree TREE.json] --svg FILE.svg | --html FILE.html`: draws
// the scene (and the plan, and the planning tree) as an SVG figure and/or an animated,
// self-contained HTML page.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Command.h"
#include "cmgp/common/Exception.h"
#include "cmgp/io/AtomicFile.h"
#include "cmgp/domain/Plan.h"
#include "cmgp/io/PlanReader.h"
#include "cmgp/checker/PlanVerdict.h"
#include "cmgp/domain/Problem.h"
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
    "                    intermediate poses and the path of the centre, with a legend; every step\n"
    "                    that breaks a rule of `cmgp check` outlined in red\n"
    "  --html FILE.html  one self-contained page (no network) that animates the plan: play / pause,\n"
    "                    step, scrub, speed, and a panel with each step's event, pose, contact modes and\n"
    "                    forces, and at a step that breaks a rule of `cmgp check` the rule and what is\n"
    "                    wrong; open it with #autoplay to start playing on load\n"
    "  --tree TREE.json  also draw the planning tree that `cmgp plan --tree` wrote (the page gets its\n"
    "                    show / hide toggle); it must be of the same problem\n"
    "At least one of --svg and --html is required; both may be given. Outputs are written atomically\n"
    "and never onto an input file.\n";

int runRender(const std::vector<std::string>& arguments) {
    ArgumentParser parser({"--svg", "--html", "--tree"}, {});
    parser.parse(arguments, 1, 2);
    const std::string& problemPath = parser.positional()[0];
    const std::optional<std::string> planPath =
        parser.positional().size() > 1 ? std::optional<std::string>(parser.positional()[1]) : std::nullopt;
    const std::optional<std::string> svgPath = parser.value("--svg");
    const std::optional<std::string> htmlPath = parser.value("--html");
    const std::optional<std::string> treePath = parser.value("--tree");
    if (!svgPath && !htmlPath) throw UsageError("--svg / --html: give at least one output file (see --help)");

    std::vector<InputFile> inputs{{"the problem file", problemPath}};
    if (planPath) inputs.push_back({"the plan file", *planPath});
    if (treePath) inputs.push_back({"the tree file", *treePath});
    std::vector<OutputFile> outputs;
    if (svgPath) outputs.push_back({"--svg", *svgPath});
    if (htmlPath) outputs.push_back({"--html", *htmlPath});
    checkOutputFiles(outputs, inputs);

    const Problem problem = loadProblem(problemPath);
    std::optional<Plan> plan;
    if (planPath) {
        const Plan read = readPlan(*planPath);
        CMGP_THROW_UNLESS(read.problemName == problem.name, *planPath << ": problem: the plan is for problem \""
                                                                      << read.problemName << "\", but " << problemPath
                                                                      << " is \"" << problem.name << "\"");
        // The steps that break a rule are marked: the checker's verdict, never the file's.
        plan = checkedPlan(problem, read);
    }
    std::optional<PlanningTree> tree;
    if (treePath) {
        TreeFile read = readTree(*treePath);
        CMGP_THROW_UNLESS(read.problemName == problem.name, *treePath << ": problem: the tree is for problem \""
                                                                      << read.problemName << "\", but " << problemPath
                                                                      << " is \"" << problem.name << "\"");
        tree = std::move(read.tree);
    }
    const Plan* drawn = plan ? &*plan : nullptr;
    const PlanningTree* drawnTree = tree ? &*tree : nullptr;
    // Render everything before writing anything, so bad input leaves no file behind.
    std::vector<std::pair<std::string, std::string>> files;
    if (svgPath) files.emplace_back(*svgPath, renderSvg(problem, drawn, drawnTree));
    if (htmlPath) files.emplace_back(*htmlPath, renderHtml(problem, drawn, drawnTree));
    for (const auto& [path, contents] : files) writeFileAtomically(path, contents);
    return kSuccess;
}

const CommandRegistration kRenderRegistration{
    Command{"render", "draws the scene (and a plan) as an SVG figure or an animated HTML viewer",
            "PROBLEM.yaml [PLAN.json] [--tree TREE.json] --svg FILE.svg | --html FILE.html", kRenderHelp, &runRender}};

}  // namespace

}  // namespace cmgp::cli
