#pragma once

/**
 * \file
 * \brief One problem with everything the planners, propagators and validity checkers share: the
 * contact detector, the physics parameters, the finger perimeter and the integrator. It does not
 * change while planning; the scratch that solving QPs writes is a ManipulationData (createData()),
 * one per thread.
 */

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

    /**
     * \brief The defaults for a problem: the tolerated penetrations and the back-off window scale
     * with the object where its eps_pen (plan rule 2) is below the fixed defaults.
     * @param[in] problem a validated problem
     * @return maxPenetration and fingerTolerance = min(1e-3, eps_pen / 2), backoffWindow =
     * min(1e-4, eps_pen / 20) [m], everything else at its default
     */
    static PhysicsParameters forProblem(const Problem& problem);
};

/**
 * \brief A problem prepared for planning (Pinocchio's model): immutable after construction, so
 * every method is safe to call from any number of threads. What a QP writes lives in the
 * ManipulationData each caller owns.
 */
class ManipulationModel {
public:
    /**
     * \brief Builds the contact detector and the finger perimeter of a problem.
     * @param[in] problem a validated problem (taken over)
     * @param[in] parameters physics tunables
     * @throws cmgp::Exception if contactBand is outside (0, 1e-2] m or maxPenetration outside
     * (0, eps_pen) (the plan checker's limits), the ContactDetector rejects the geometry, a
     * forbidden segment is not on the object outline, the forbidden segments cover the whole
     * outline, or the ForwardIntegrator or the ModeQp rejects its parameters
     */
    ManipulationModel(Problem problem, PhysicsParameters parameters);
    /// \brief A problem prepared with PhysicsParameters::forProblem().
    /// @param[in] problem a validated problem (taken over)
    /// @throws cmgp::Exception as the constructor with parameters
    explicit ManipulationModel(Problem problem);
    /// The integrator refers to the detector and every data to nothing: data may outlive the model.
    ~ManipulationModel();

    /// \brief The problem.
    /// @return the problem given at construction
    const Problem& problem() const { return problem_; }
    /// \brief The physics tunables.
    /// @return the parameters, with enumeration.characteristicLength set to the problem's
    const PhysicsParameters& parameters() const { return parameters_; }
    /// \brief The contact detector of the problem's object and environment.
    /// @return the shared, thread-safe detector
    const ContactDetector& detector() const { return *detector_; }
    /// \brief The physical constants.
    /// @return MechanicsModel::fromProblem(problem())
    const MechanicsModel& mechanics() const { return mechanics_; }

    /// \brief The finger perimeter: the parts of the object outline fingers may touch.
    /// @return arcs [s0, s1] [m] (forbidden segments removed), sorted, within [0, L], never empty
    const std::vector<std::pair<double, double>>& allowedArcs() const { return allowedArcs_; }

    /// \brief The finger contact at an arc coordinate of the object outline.
    /// @param[in] s arc coordinate [m], wrapped into [0, L)
    /// @return point p_OC on the outline [m] and inward normal n_O, object frame, distance 0
    Contact fingerContact(double s) const;
    /// @param[in] fingers one arc coordinate [m] per finger, or none when off the object
    /// @return fingerContact() of each finger on the object, none for the others, in finger order
    FingerContacts fingerContacts(const FingerCoordinates& fingers) const;
    /// @return the problem's initial fingers projected onto the outline, every finger off the object
    /// when it gives none
    FingerCoordinates initialFingers() const;

    /// \brief Environment contacts at a pose (ContactDetector::contacts()).
    /// @param[in] X_WO object pose in the world
    /// @return contacts with points p_WC [m] and normals n_W, world frame, in detector order
    std::vector<Contact> contacts(const Pose2& X_WO) const { return detector_->contacts(X_WO); }

    /// \brief Every feasible mode of the contacts at a pose: enumerateContactModes() of the touching
    /// contacts (gap <= MechanicsModel::forceGap), every other contact separate.
    /// @param[in] contacts_W contacts at X_WO, world frame, e.g. from contacts()
    /// @param[in] X_WO object pose in the world
    /// @return the feasible modes, one state per contact of contacts_W, sorted by letters, with
    /// witness body twists of the touching contacts' modes
    /// @throws cmgp::Exception if a contact is not finite or has a zero normal, or
    /// parameters().enumeration.tolerance is negative or not finite
    std::vector<EnumeratedMode> modes(const std::vector<Contact>& contacts_W, const Pose2& X_WO) const;

    /**
     * \brief Whether a finger may be placed at an arc coordinate.
     * @param[in] finger finger index; < the number of finger workspaces when the problem has any
     * (not checked)
     * @param[in] s arc coordinate on the object outline [m], wrapped
     * @param[in] X_WO object pose in the world
     * @return true when the finger disk is clear of the environment within the integrator's finger
     * tolerance and its centre is inside the finger's workspace (if any)
     */
    bool fingerPlacementValid(unsigned int finger, double s, const Pose2& X_WO) const;

    /// \brief Whether the object may be at a pose.
    /// @param[in] X_WO object pose in the world
    /// @return true when the penetration depth is at most the detector's maxPenetration
    bool poseValid(const Pose2& X_WO) const;

    /// @return FORWARD-INTEGRATE for the problem, with parameters().integrator
    const ForwardIntegrator& integrator() const { return *integrator_; }

    /**
     * \brief A fresh workspace for one thread: every call that solves a mode QP (the integrator,
     * the planners' checks) takes one and writes only it.
     * @return a data with a ModeQp of mechanics() and parameters().modeQp
     */
    ManipulationData createData() const { return ManipulationData(mechanics_, parameters_.modeQp); }

    /**
     * \brief The calling thread's own data for this model, made on first use, for the callbacks
     * OMPL calls const from every planner that shares a SpaceInformation (the propagator, the
     * physics validity checker), which can neither own one data nor take one. A thread keeps one
     * data, for the model it used last; code that can own its data should (createData()).
     * @return a data that only the calling thread uses, valid until it asks for another model's
     */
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
