#include "cmgp/spaces/PerimeterStateSpace.h"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "cmgp/common/Exception.h"

namespace cmgp {

namespace {

// A state-space type id above ompl::base::STATE_SPACE_TYPE_COUNT (it enters the space signature).
constexpr int kPerimeterStateSpaceType = ompl::base::STATE_SPACE_TYPE_COUNT + 101;

// Two coordinates closer than this fraction of L are the same state (equalStates).
constexpr double kEqualityFraction = 1e-12;

// The default projection's cells: this many per perimeter.
constexpr double kCellsPerPerimeter = 20.0;

}  // namespace

PerimeterStateSpace::PerimeterStateSpace(unsigned int fingerCount, double perimeter,
                                         std::vector<std::pair<double, double>> allowedArcs)
    : fingerCount_(fingerCount), perimeter_(perimeter), allowedArcs_(std::move(allowedArcs)) {
    CMGP_THROW_UNLESS(fingerCount_ >= 1, "PerimeterStateSpace: at least one finger is needed");
    CMGP_THROW_UNLESS(std::isfinite(perimeter_) && perimeter_ > 0.0, "PerimeterStateSpace: perimeter must be > 0");
    if (allowedArcs_.empty()) allowedArcs_.emplace_back(0.0, perimeter_);
    std::sort(allowedArcs_.begin(), allowedArcs_.end());
    double previousEnd = 0.0;
    for (const auto& [s0, s1] : allowedArcs_) {
        CMGP_THROW_UNLESS(s0 >= previousEnd && s1 > s0 && s1 <= perimeter_,
                          "PerimeterStateSpace: allowed arcs must be disjoint, non-empty and within [0, L]");
        allowedLength_ += s1 - s0;
        previousEnd = s1;
    }
    setName("Perimeter" + getName());
    type_ = kPerimeterStateSpaceType;
}

double PerimeterStateSpace::allowedArcCoordinate(double u) const {
    for (const auto& [s0, s1] : allowedArcs_) {
        if (u < s1 - s0) return wrap(s0 + u);
        u -= s1 - s0;
    }
    return wrap(allowedArcs_.back().second);
}

bool PerimeterStateSpace::isAllowed(double s) const {
    // The seam: s = 0 is also s = L, the end of an arc that reaches the end of the outline.
    return std::any_of(allowedArcs_.begin(), allowedArcs_.end(), [this, s](const auto& arc) {
        return (s >= arc.first && s <= arc.second) || (s + perimeter_ >= arc.first && s + perimeter_ <= arc.second);
    });
}

double PerimeterStateSpace::wrap(double s) const {
    double wrapped = std::fmod(s, perimeter_);
    if (wrapped < 0.0) wrapped += perimeter_;
    // fmod(-1e-17, L) + L rounds to exactly L: fold it back onto the seam.
    if (wrapped >= perimeter_) wrapped = 0.0;
    return wrapped;
}

double PerimeterStateSpace::arcDistance(double a, double b) const {
    const double d = std::abs(a - b);
    return std::min(d, perimeter_ - d);
}

double PerimeterStateSpace::getMaximumExtent() const { return std::sqrt(double(fingerCount_)) * perimeter_ / 2.0; }

double PerimeterStateSpace::getMeasure() const { return std::pow(perimeter_, double(fingerCount_)); }

void PerimeterStateSpace::enforceBounds(ompl::base::State* state) const {
    auto* s = state->as<StateType>();
    for (unsigned int i = 0; i < fingerCount_; ++i) {
        if (isOnObject(s->values[i])) s->values[i] = wrap(s->values[i]);
    }
}

bool PerimeterStateSpace::satisfiesBounds(const ompl::base::State* state) const {
    const auto* s = state->as<StateType>();
    for (unsigned int i = 0; i < fingerCount_; ++i) {
        const double v = s->values[i];
        if (isOnObject(v) && !(v >= 0.0 && v < perimeter_)) return false;
    }
    return true;
}

void PerimeterStateSpace::copyState(ompl::base::State* destination, const ompl::base::State* source) const {
    std::memcpy(destination->as<StateType>()->values, source->as<StateType>()->values,
                fingerCount_ * sizeof(double));
}

double PerimeterStateSpace::distance(const ompl::base::State* state1, const ompl::base::State* state2) const {
    const auto* a = state1->as<StateType>();
    const auto* b = state2->as<StateType>();
    double sum = 0.0;
    for (unsigned int i = 0; i < fingerCount_; ++i) {
        const bool onA = isOnObject(a->values[i]);
        const bool onB = isOnObject(b->values[i]);
        double d = 0.0;
        if (onA && onB) {
            d = arcDistance(a->values[i], b->values[i]);
        } else if (onA != onB) {
            d = perimeter_ / 2.0;
        }
        sum += d * d;
    }
    return std::sqrt(sum);
}

unsigned int PerimeterStateSpace::getSerializationLength() const { return fingerCount_ * sizeof(double); }

void PerimeterStateSpace::serialize(void* serialization, const ompl::base::State* state) const {
    std::memcpy(serialization, state->as<StateType>()->values, fingerCount_ * sizeof(double));
}

void PerimeterStateSpace::deserialize(ompl::base::State* state, const void* serialization) const {
    std::memcpy(state->as<StateType>()->values, serialization, fingerCount_ * sizeof(double));
}

bool PerimeterStateSpace::equalStates(const ompl::base::State* state1, const ompl::base::State* state2) const {
    const auto* a = state1->as<StateType>();
    const auto* b = state2->as<StateType>();
    for (unsigned int i = 0; i < fingerCount_; ++i) {
        const bool onA = isOnObject(a->values[i]);
        if (onA != isOnObject(b->values[i])) return false;
        if (onA && arcDistance(a->values[i], b->values[i]) > kEqualityFraction * perimeter_) return false;
    }
    return true;
}

void PerimeterStateSpace::interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                                      ompl::base::State* state) const {
    const auto* a = from->as<StateType>();
    const auto* b = to->as<StateType>();
    auto* out = state->as<StateType>();
    for (unsigned int i = 0; i < fingerCount_; ++i) {
        const double va = a->values[i];
        const double vb = b->values[i];
        if (!isOnObject(va) || !isOnObject(vb)) {
            // A finger lifting off or landing: a discrete switch half-way.
            out->values[i] = t < 0.5 ? va : vb;
            continue;
        }
        double delta = vb - va;
        if (delta > perimeter_ / 2.0) delta -= perimeter_;
        if (delta < -perimeter_ / 2.0) delta += perimeter_;
        out->values[i] = wrap(va + t * delta);
    }
}

ompl::base::StateSamplerPtr PerimeterStateSpace::allocDefaultStateSampler() const {
    return std::make_shared<PerimeterStateSampler>(this);
}

ompl::base::State* PerimeterStateSpace::allocState() const {
    auto* state = new StateType();
    state->values = new double[fingerCount_];
    std::fill(state->values, state->values + fingerCount_, kOffObject);
    return state;
}

void PerimeterStateSpace::freeState(ompl::base::State* state) const {
    auto* s = static_cast<StateType*>(state);
    delete[] s->values;
    delete s;
}

double* PerimeterStateSpace::getValueAddressAtIndex(ompl::base::State* state, unsigned int index) const {
    return index < fingerCount_ ? state->as<StateType>()->values + index : nullptr;
}

void PerimeterStateSpace::printState(const ompl::base::State* state, std::ostream& out) const {
    const auto* s = state->as<StateType>();
    out << "PerimeterState [";
    for (unsigned int i = 0; i < fingerCount_; ++i) {
        if (i > 0) out << " ";
        if (isOnObject(s->values[i])) {
            out << s->values[i];
        } else {
            out << "off";
        }
    }
    out << "]\n";
}

void PerimeterStateSpace::printSettings(std::ostream& out) const {
    out << "Perimeter state space '" << getName() << "': " << fingerCount_ << " fingers on an outline of length "
        << perimeter_ << " m (" << allowedLength_ << " m allowed)\n";
}

void PerimeterStateSpace::registerProjections() {
    // Project onto the first one or two finger coordinates, cells of L / 20.
    class FingerProjection : public ompl::base::ProjectionEvaluator {
    public:
        explicit FingerProjection(const PerimeterStateSpace* space)
            : ompl::base::ProjectionEvaluator(space), perimeterSpace_(space) {}
        unsigned int getDimension() const override { return std::min(2u, perimeterSpace_->fingerCount()); }
        void defaultCellSizes() override {
            cellSizes_.assign(getDimension(), perimeterSpace_->perimeter() / kCellsPerPerimeter);
        }
        void project(const ompl::base::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
            const auto* s = state->as<StateType>();
            for (unsigned int i = 0; i < getDimension(); ++i) {
                projection(i) = isOnObject(s->values[i]) ? s->values[i] : -perimeterSpace_->perimeter();
            }
        }

    private:
        const PerimeterStateSpace* perimeterSpace_;
    };
    registerDefaultProjection(std::make_shared<FingerProjection>(this));
}

PerimeterStateSampler::PerimeterStateSampler(const PerimeterStateSpace* space)
    : ompl::base::StateSampler(space), perimeterSpace_(space) {}

void PerimeterStateSampler::sampleUniform(ompl::base::State* state) {
    auto* s = state->as<PerimeterStateSpace::StateType>();
    for (unsigned int i = 0; i < perimeterSpace_->fingerCount(); ++i) {
        s->values[i] = perimeterSpace_->allowedArcCoordinate(rng_.uniformReal(0.0, perimeterSpace_->allowedLength()));
    }
}

double PerimeterStateSampler::snapToAllowed(double s) const {
    if (perimeterSpace_->isAllowed(s)) return s;
    double best = s;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const auto& [s0, s1] : perimeterSpace_->allowedArcs()) {
        for (double end : {s0, s1}) {
            const double d = perimeterSpace_->arcDistance(s, perimeterSpace_->wrap(end));
            if (d < bestDistance) {
                bestDistance = d;
                best = perimeterSpace_->wrap(end);
            }
        }
    }
    return best;
}

void PerimeterStateSampler::sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                                              double distance) {
    auto* s = state->as<PerimeterStateSpace::StateType>();
    const auto* c = near->as<PerimeterStateSpace::StateType>();
    for (unsigned int i = 0; i < perimeterSpace_->fingerCount(); ++i) {
        const std::optional<double> centre = c->coordinate(i);
        s->setCoordinate(i, centre ? std::optional<double>(snapToAllowed(
                                         perimeterSpace_->wrap(*centre + rng_.uniformReal(-distance, distance))))
                                   : std::nullopt);
    }
}

void PerimeterStateSampler::sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                                           double stdDev) {
    auto* s = state->as<PerimeterStateSpace::StateType>();
    const auto* c = mean->as<PerimeterStateSpace::StateType>();
    for (unsigned int i = 0; i < perimeterSpace_->fingerCount(); ++i) {
        const std::optional<double> centre = c->coordinate(i);
        s->setCoordinate(i, centre ? std::optional<double>(
                                         snapToAllowed(perimeterSpace_->wrap(*centre + rng_.gaussian(0.0, stdDev))))
                                   : std::nullopt);
    }
}

}  // namespace cmgp
