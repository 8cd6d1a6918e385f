#pragma once

/// \file
/// \brief One problem with everything the planners, propagators and validity checkers share.

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cmgp/geometry/Contact.h"
#include "cmgp/geometry/ContactDetector.h"
#include "cmgp/domain/Problem.h"
#include "cmgp/mechanics/Fingers.h"
#include "cmgp/mechanics/ForwardIntegrator.h"
#include "cmgp/mechanics/ManipulationData.h"
#include "cmgp/mechanics/ModeQp.h"
#include "cmgp/modes/ModeEnumeration.h"

namespace cmgp {

/// \brief All physics tunables of one planning setup (shared by planner, propagator and checker).
struct PhysicsParameters {
    ContactDetectorParameters contacts;      ///< contact band and tolerated penetration [m]
    ForwardIntegratorParameters integrator;  ///< step bounds, stopping tolerances, contact tracking
    ModeQpParameters modeQp;                 ///< regularisation, margins and depth gain of the mode QP
    /// Sign tolerance of mode enumeration; its characteristicLength is replaced by the problem's.
    ModeEnumerationParameters enumeration;

    /// \brief The defaults, scaled down for a small object (eps_pen of plan rule 2): maxPenetration and
    /// fingerTolerance = min(1e-3, eps_pen / 2), backoffWindow = min(1e-4, eps_pen / 20) [m].
    static PhysicsParameters forProblem(const Problem& problem);
};

/// \brief A problem prepared for planning (Pinocchio's model): the contact detector, physics
/// parameters, finger perimeter and integrator. Immutable, so every method is thread-safe.
class ManipulationModel {
public:
    /// \brief Builds the contact detector and the finger perimeter of a validated problem.
    /// @throws cmgp::Exception if contactBand is outside (0, 1e-2] m or maxPenetration outside
    /// (0, eps_pen) (the plan checker's limits), a forbidden segment is not on the outline or they
    /// cover all of it, or the ContactDetector, ForwardIntegrator or ModeQp rejects its input
    ManipulationModel(Problem problem, PhysicsParameters parameters);
    /// \brief A problem prepared with PhysicsParameters::forProblem().
    /// @throws cmgp::Exception as the constructor with parameters
    explicit ManipulationModel(Problem problem);
    /// The integrator refers to the detector and every data to nothing: data may outlive the model.
    ~ManipulationModel();

    const Problem& problem() const { return problem_; }  ///< the problem given at construction
    /// \brief The tunables, with enumeration.characteristicLength set to the problem's.
    const PhysicsParameters& parameters() const { return parameters_; }
    /// \brief The shared, thread-safe contact detector of the problem's object and environment.
    const ContactDetector& detector() const { return *detector_; }
    const MechanicsModel& mechanics() const { return mechanics_; }  ///< MechanicsModel::fromProblem(problem())

    /// \brief The finger perimeter: arcs [s0, s1] [m] of the outline fingers may touch (forbidden
    /// segments removed), sorted, within [0, L], never empty.
    const std::vector<std::pair<double, double>>& allowedArcs() const { return allowedArcs_; }

    /// \brief The finger contact at arc coordinate s [m] (wrapped into [0, L)): p_OC [m] and inward
    /// n_O, object frame, distance 0.
    Contact fingerContact(double s) const;
    /// \brief fingerContact() of each finger on the object, none for the others, in finger order.
    FingerContacts fingerContacts(const FingerCoordinates& fingers) const;
    /// \brief The problem's initial fingers projected onto the outline; all off when it gives none.
    FingerCoordinates initialFingers() const;

    /// \brief Environment contacts at X_WO (ContactDetector::contacts()): p_WC [m], n_W, world frame.
    std::vector<Contact> contacts(const Pose2& X_WO) const { return detector_->contacts(X_WO); }

    /// \brief enumerateContactModes() of the touching contacts at X_WO (gap <= MechanicsModel::forceGap),
    /// every other contact of contacts_W separate (docs/mechanics.md 7.3 item 3).
    /// @throws cmgp::Exception if a contact is not finite or has a zero normal, or
    /// parameters().enumeration.tolerance is negative or not finite
    std::vector<EnumeratedMode> modes(const std::vector<Contact>& contacts_W, const Pose2& X_WO) const;

    /// \brief Whether finger `finger`'s disk at arc coordinate s [m] is clear within fingerTolerance and
    /// inside its workspace, if the problem has any (`finger` is then not range-checked).
    bool fingerPlacementValid(unsigned int finger, double s, const Pose2& X_WO) const;

    /// \brief Whether the penetration depth at X_WO is at most the detector's maxPenetration.
    bool poseValid(const Pose2& X_WO) const;

    /// \brief FORWARD-INTEGRATE for the problem, with parameters().integrator.
    const ForwardIntegrator& integrator() const { return *integrator_; }

    /// \brief A fresh workspace for one thread, to pass to every call that solves a mode QP.
    ManipulationData createData() const { return ManipulationData(mechanics_, parameters_.modeQp); }

    /// \brief The calling thread's own data for this model, made on first use, for OMPL's const
    /// callbacks (propagator, physics validity checker) that can neither own nor take one. A thread
    /// keeps one, for the model it used last; code that can own its data should (createData()).
    ManipulationData& threadData() const;

private:
    Problem problem_;
    PhysicsParameters parameters_;
    MechanicsModel mechanics_;
    std::unique_ptr<ContactDetector> detector_;
    std::vector<std::pair<double, double>> allowedArcs_;
    std::unique_ptr<const ForwardIntegrator> integrator_;  ///< refers to *detector_
    std::uint64_t id_;  ///< unique in the process, so threadData() never serves another model's data
};

}  // namespace cmgp
