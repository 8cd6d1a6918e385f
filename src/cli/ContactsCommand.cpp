// `cmgp contacts PROBLEM.yaml --pose X,Y,THETA` and `cmgp modes PROBLEM.yaml --pose X,Y,THETA`:
// the object-environment contacts at a pose (world frame, normals into the object) and every
// kinematically feasible contact mode for them, as JSON.

#include <iostream>
#include <nlohmann/json.hpp>

#include "Command.h"
#include "cmgp/io/ProblemLoader.h"
#include "cmgp/mechanics/ManipulationModel.h"
#include "cmgp/planners/ManipulationSetup.h"

namespace cmgp::cli {

namespace {

// The problem's model (physics parameters from its planner block) and the --pose argument.
struct PoseQuery {
    std::shared_ptr<ManipulationModel> model;
    Pose2 pose;
};

PoseQuery parsePoseQuery(const std::vector<std::string>& arguments) {
    ArgumentParser parser({"--pose"}, {});
    parser.parse(arguments, 1, 1);
    const auto poseText = parser.value("--pose");
    if (!poseText) throw UsageError("--pose: required (X,Y,THETA)");
    const Pose2 pose = parsePose(*poseText, "--pose");
    Problem problem = loadProblem(parser.positional()[0]);
    const PhysicsParameters physics = ManipulationSetup::physicsFrom(problem, ManipulationSetup::problemSettings(problem));
    return {std::make_shared<ManipulationModel>(std::move(problem), physics), pose};
}

nlohmann::json contactsJson(const std::vector<Contact>& contacts) {
    nlohmann::json list = nlohmann::json::array();
    for (const Contact& c : contacts) {
        list.push_back({{"point", {c.point.x(), c.point.y()}},
                        {"normal", {c.normal.x(), c.normal.y()}},
                        {"distance", c.distance}});
    }
    return list;
}

int runContacts(const std::vector<std::string>& arguments) {
    const PoseQuery query = parsePoseQuery(arguments);
    nlohmann::json output = {{"contacts", contactsJson(query.model->contacts(query.pose))}};
    printToStandardOutput(output.dump(2) + "\n");
    return kSuccess;
}

int runModes(const std::vector<std::string>& arguments) {
    const PoseQuery query = parsePoseQuery(arguments);
    const std::vector<Contact> contacts = query.model->contacts(query.pose);
    nlohmann::json modes = nlohmann::json::array();
    for (const EnumeratedMode& mode : query.model->modes(contacts, query.pose)) {
        nlohmann::json states = nlohmann::json::array();
        for (ContactState state : mode.mode.states()) states.push_back(contactStateName(state));
        modes.push_back(states);
    }
    nlohmann::json output = {{"contacts", contactsJson(contacts)}, {"modes", modes}};
    printToStandardOutput(output.dump(2) + "\n");
    return kSuccess;
}

const CommandRegistration contactsRegistration({
    "contacts",
    "prints the object-environment contacts at a pose, as JSON",
    "PROBLEM.yaml --pose X,Y,THETA",
    "Prints, as JSON, every object-environment contact within the contact band (the problem's\n"
    "planner.contact_band, default 0.01 m) at the object pose X,Y,THETA (metres, radians):\n"
    "  {\"contacts\": [{\"point\": [x, y], \"normal\": [nx, ny], \"distance\": d}, ...]}\n"
    "World frame; normals point from the environment into the object; d < 0 is penetration.\n",
    runContacts,
});

const CommandRegistration modesRegistration({
    "modes",
    "prints the contacts at a pose and every kinematically feasible contact mode, as JSON",
    "PROBLEM.yaml --pose X,Y,THETA",
    "Prints, as JSON, the contacts at the pose (as `cmgp contacts`) and every kinematically feasible\n"
    "contact mode of them, one state per contact in contact order:\n"
    "  {\"contacts\": [...], \"modes\": [[\"fixed\", \"separate\"], ...]}\n"
    "States: fixed, separate, right-slide (the object's contact point moves along +t, t = (n_y, -n_x)),\n"
    "left-slide.\n",
    runModes,
});

}  // namespace

}  // namespace cmgp::cli
