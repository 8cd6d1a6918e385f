#include "cmgp/spaces/ContactModeControlSpace.h"

#include <cstring>

#include "cmgp/common/Exception.h"

namespace cmgp {

namespace {

using Kind = ContactModeControlSpace::Kind;
using ControlType = ContactModeControlSpace::ControlType;

// Serialized layout, all doubles: kind, target x, y, theta, theta centre, n finger coordinates,
// contact count, then per contact (feature kind, object index, ring, environment index, state).
constexpr unsigned int kHeaderValues = 5;
constexpr unsigned int kValuesPerContact = 5;

double encodeState(ContactState state) { return static_cast<double>(static_cast<int>(state)); }
ContactState decodeState(double value) { return static_cast<ContactState>(static_cast<int>(value)); }

}  // namespace

ContactModeControlSpace::ContactModeControlSpace(const std::shared_ptr<ManipulationStateSpace>& stateSpace)
    : ompl::control::ControlSpace(stateSpace), manipulationSpace_(stateSpace) {
    setName("ContactMode" + getName());
}

unsigned int ContactModeControlSpace::getDimension() const { return 3 + manipulationSpace_->fingerCount(); }

ompl::control::Control* ContactModeControlSpace::allocControl() const {
    auto* control = new ControlType();
    control->fingers.assign(manipulationSpace_->fingerCount(), std::nullopt);
    return control;
}

void ContactModeControlSpace::freeControl(ompl::control::Control* control) const {
    delete static_cast<ControlType*>(control);
}

void ContactModeControlSpace::copyControl(ompl::control::Control* destination,
                                          const ompl::control::Control* source) const {
    auto* to = destination->as<ControlType>();
    const auto* from = source->as<ControlType>();
    to->kind = from->kind;
    to->move = from->move;
    to->fingers = from->fingers;
}

bool ContactModeControlSpace::equalControls(const ompl::control::Control* control1,
                                            const ompl::control::Control* control2) const {
    const auto* a = control1->as<ControlType>();
    const auto* b = control2->as<ControlType>();
    if (a->kind != b->kind) return false;
    switch (a->kind) {
        case Kind::kHold:
            return true;
        case Kind::kRelocate:
            return a->fingers == b->fingers;
        case Kind::kMove:
            if (a->move.target.vector() != b->move.target.vector() || a->move.thetaCentre != b->move.thetaCentre ||
                a->move.mode.size() != b->move.mode.size()) {
                return false;
            }
            for (std::size_t i = 0; i < a->move.mode.size(); ++i) {
                if (a->move.mode[i].feature != b->move.mode[i].feature ||
                    a->move.mode[i].state != b->move.mode[i].state) {
                    return false;
                }
            }
            return true;
    }
    return false;
}

void ContactModeControlSpace::nullControl(ompl::control::Control* control) const {
    auto* c = control->as<ControlType>();
    c->kind = Kind::kHold;
    c->move = MoveCommand{};
    c->fingers.assign(manipulationSpace_->fingerCount(), std::nullopt);
}

ompl::control::ControlSamplerPtr ContactModeControlSpace::allocDefaultControlSampler() const {
    return std::make_shared<RandomModeControlSampler>(this);
}

void ContactModeControlSpace::printControl(const ompl::control::Control* control, std::ostream& out) const {
    const auto* c = control->as<ControlType>();
    switch (c->kind) {
        case Kind::kHold:
            out << "ContactModeControl [hold]\n";
            return;
        case Kind::kRelocate:
            out << "ContactModeControl [relocate";
            for (const std::optional<double>& s : c->fingers) {
                out << " ";
                if (s) {
                    out << *s;
                } else {
                    out << "off";
                }
            }
            out << "]\n";
            return;
        case Kind::kMove:
            out << "ContactModeControl [move ";
            for (const FeatureMode& m : c->move.mode) out << contactStateLetter(m.state);
            out << " -> (" << c->move.target.x() << ", " << c->move.target.y() << ", " << c->move.target.theta
                << ")]\n";
            return;
    }
}

void ContactModeControlSpace::printSettings(std::ostream& out) const {
    out << "Contact-mode control space '" << getName() << "' (move under a contact mode, relocate fingers, hold)\n";
}

unsigned int ContactModeControlSpace::getSerializationLength() const {
    return (kHeaderValues + manipulationSpace_->fingerCount() + 1 + kMaxSerializedContacts * kValuesPerContact) *
           sizeof(double);
}

void ContactModeControlSpace::serialize(void* serialization, const ompl::control::Control* control) const {
    const auto* c = control->as<ControlType>();
    CMGP_THROW_UNLESS(c->move.mode.size() <= kMaxSerializedContacts,
                      "ContactModeControlSpace: a mode with " << c->move.mode.size() << " contacts exceeds the "
                                                              << kMaxSerializedContacts << " that can be serialized");
    std::vector<double> values(getSerializationLength() / sizeof(double), 0.0);
    std::size_t k = 0;
    values[k++] = static_cast<double>(static_cast<int>(c->kind));
    values[k++] = c->move.target.x();
    values[k++] = c->move.target.y();
    values[k++] = c->move.target.theta;
    values[k++] = c->move.thetaCentre;
    for (const std::optional<double>& s : c->fingers) values[k++] = PerimeterStateSpace::encode(s);
    values[k++] = static_cast<double>(c->move.mode.size());
    for (const FeatureMode& m : c->move.mode) {
        values[k++] = static_cast<double>(static_cast<int>(m.feature.kind));
        values[k++] = m.feature.objectIndex;
        values[k++] = m.feature.environmentRing;
        values[k++] = m.feature.environmentIndex;
        values[k++] = encodeState(m.state);
    }
    std::memcpy(serialization, values.data(), values.size() * sizeof(double));
}

void ContactModeControlSpace::deserialize(ompl::control::Control* control, const void* serialization) const {
    auto* c = control->as<ControlType>();
    std::vector<double> values(getSerializationLength() / sizeof(double));
    std::memcpy(values.data(), serialization, values.size() * sizeof(double));
    std::size_t k = 0;
    c->kind = static_cast<Kind>(static_cast<int>(values[k++]));
    const double x = values[k++];
    const double y = values[k++];
    c->move.target = Pose2(x, y, values[k++]);
    c->move.thetaCentre = values[k++];
    for (std::optional<double>& s : c->fingers) s = PerimeterStateSpace::decode(values[k++]);
    const auto count = static_cast<std::size_t>(values[k++]);
    c->move.mode.resize(count);
    for (FeatureMode& m : c->move.mode) {
        m.feature.kind = static_cast<ContactFeature::Kind>(static_cast<int>(values[k++]));
        m.feature.objectIndex = static_cast<int>(values[k++]);
        m.feature.environmentRing = static_cast<int>(values[k++]);
        m.feature.environmentIndex = static_cast<int>(values[k++]);
        m.state = decodeState(values[k++]);
    }
}

RandomModeControlSampler::RandomModeControlSampler(const ContactModeControlSpace* space, double relocationProbability)
    : ompl::control::ControlSampler(space), modeSpace_(space), relocationProbability_(relocationProbability) {}

void RandomModeControlSampler::sampleRelocation(ompl::control::Control* control) {
    auto* c = control->as<ControlType>();
    const PerimeterStateSpace& perimeter = modeSpace_->manipulationSpace().perimeterSpace();
    c->kind = Kind::kRelocate;
    c->move = MoveCommand{};
    c->fingers.resize(perimeter.fingerCount());
    for (std::optional<double>& s : c->fingers) {
        s = perimeter.allowedArcCoordinate(rng_.uniformReal(0.0, perimeter.allowedLength()));
    }
}

void RandomModeControlSampler::sample(ompl::control::Control* control) { sampleRelocation(control); }

void RandomModeControlSampler::sample(ompl::control::Control* control, const ompl::base::State* state) {
    if (rng_.uniform01() < relocationProbability_) {
        sampleRelocation(control);
        return;
    }
    const ManipulationModel& model = modeSpace_->manipulationSpace().model();
    const Pose2 X_WO = ManipulationStateSpace::pose(state);
    const std::vector<EnumeratedMode> modes = model.modes(model.contacts(X_WO), X_WO);
    const EnumeratedMode& mode = modes[static_cast<std::size_t>(rng_.uniformInt(0, int(modes.size()) - 1))];
    const auto& bounds = model.problem().bounds;
    const Pose2 target(rng_.uniformReal(bounds[0].first, bounds[0].second),
                       rng_.uniformReal(bounds[1].first, bounds[1].second),
                       rng_.uniformReal(bounds[2].first, bounds[2].second));
    auto* c = control->as<ControlType>();
    c->kind = Kind::kMove;
    c->move = model.integrator().moveCommand(X_WO, mode.mode, target);
}

void RandomModeControlSampler::sampleNext(ompl::control::Control* control, const ompl::control::Control* /*previous*/) {
    sample(control);
}

void RandomModeControlSampler::sampleNext(ompl::control::Control* control, const ompl::control::Control* /*previous*/,
                                          const ompl::base::State* state) {
    sample(control, state);
}

}  // namespace cmgp
