#include "cmgp/modes/ModeEnumeration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "cmgp/qp/ActiveSetQpSolver.h"
#include "support/TestUtilities.h"

namespace cmgp {
namespace {


Contact makeContact(double px, double py, double nx, double ny) {
    Contact c;
    c.point = Vector2(px, py);
    c.normal = Vector2(nx, ny).normalized();
    return c;
}

std::set<std::string> modeSet(const std::vector<EnumeratedMode>& modes) {
    std::set<std::string> letters;
    for (const EnumeratedMode& m : modes) letters.insert(m.mode.toString());
    return letters;
}

std::set<std::string> enumerateSet(const std::vector<Contact>& contacts, const ModeEnumerationParameters& p = {}) {
    return modeSet(enumerateContactModes(contacts, p));
}

std::set<std::string> splitModes(const std::string& spaceSeparated) {
    std::set<std::string> letters;
    std::string current;
    for (char c : spaceSeparated + " ") {
        if (c == ' ') {
            if (!current.empty()) letters.insert(current);
            current.clear();
        } else {
            current.push_back(c);
        }
    }
    return letters;
}

// The worked examples of docs/mechanics.md 4.6 (contacts (p; n) in the object frame).
struct WorkedExample {
    std::string id;
    std::vector<Contact> contacts;
    std::string modes;
};

std::vector<WorkedExample> workedExamples() {
    return {
        {"E1", {makeContact(0, -1, 0, 1)}, "f l r s"},
        {"E13", {makeContact(0, 0, 0, 1)}, "f l r s"},
        {"E2", {makeContact(-1, -0.5, 0, 1), makeContact(1, -0.5, 0, 1)}, "ff fs ll ls rr rs sf sl sr ss"},
        {"E17",
         {makeContact(-1, -0.5, 0, 1), makeContact(0, -0.5, 0, 1), makeContact(1, -0.5, 0, 1)},
         "fff fss lll lss rrr rss ssf ssl ssr sss"},
        {"E4", {makeContact(-1, -1, 1, 0), makeContact(-1, 1, 1, 0)}, "ff fs ll ls rr rs sf sl sr ss"},
        {"E3",
         {makeContact(-1, -1, 0, 1), makeContact(1, -1, 0, 1), makeContact(-1, -1, 1, 0), makeContact(-1, 1, 1, 0)},
         "ffff rrss rssf rsss sfls srss ssll ssls sssl ssss"},
        {"E15",
         {makeContact(-1, -1, 0, 1), makeContact(1, -1, 0, 1), makeContact(-1, 1, 1, 0)},
         "fff rrs rsf rss sfs sll sls srs ssl sss"},
        {"E16", {makeContact(1, -1, 0, 1), makeContact(-1, 1, 1, 0)}, "ff fs ll ls rr rs sf sl sr ss"},
        {"E14", {makeContact(-1, -1, 0, 1), makeContact(-1, -1, 1, 0)}, "ff rs sl ss"},
        {"E6",
         {makeContact(-1, 1, 1, 0), makeContact(-1, 0, 1, 0), makeContact(0, -1, 0, 1), makeContact(1, -1, 0, 1)},
         "ffff fsss llss lsss rsrs rsss slsl slss ssrr ssrs sssf sssl sssr ssss"},
        {"E5", {makeContact(-1, 0, 1, 0), makeContact(1, 0, -1, 0)}, "ff fl fr lf ll lr rf rl rr"},
        {"E12",
         {makeContact(1, 0, -1, 0), makeContact(0, 1, 0, -1), makeContact(-1, 0, 1, 0), makeContact(0, -1, 0, 1)},
         "ffff llll rrrr"},
        {"E9",
         {makeContact(0, 1, 0, -1), makeContact(1, 0.5, -1, 0), makeContact(1, -0.5, -1, 0), makeContact(-1, 0, 1, 0)},
         "ffff sllr"},
        {"E10", {makeContact(0, 1, 0, -1), makeContact(-1, 0, 1, 0)}, "ff fs ll ls rr rs sf sl sr ss"},
        {"E11", {makeContact(0.5, 1, 0, -1), makeContact(-0.5, 1, 0, -1)}, "ff fs ll ls rr rs sf sl sr ss"},
        {"E7", {makeContact(0, -1, 0, 1), makeContact(0, -1, 0, 1)}, "ff ll rr ss"},
        {"E8", {makeContact(0, -1, 0, 1), makeContact(0, -2, 0, 1)}, "ff fl fr lf ll lr rf rl rr ss"},
    };
}

/// Unit rows of the unscaled contact rows: the mode of V is defined by their signs.
Vector3 unitNormalRow(const Contact& c) { return normalRow(c).normalized(); }
Vector3 unitTangentRow(const Contact& c) { return tangentRow(c).normalized(); }

/// Checks that witness V realises `mode` at the contacts: equalities within `tolerance * |V|`,
/// strict inequalities strictly beyond it, with rows in the scaled coordinates of the enumeration.
::testing::AssertionResult witnessRealises(const std::vector<Contact>& contacts, const ContactMode& mode,
                                           const Twist2& V, double characteristicLength, double tolerance) {
    if (mode.size() != contacts.size()) return ::testing::AssertionFailure() << "mode has the wrong size";
    const Vector3 V_s(V.x(), V.y(), V.z() * characteristicLength);
    const double bound = tolerance * V_s.norm();
    auto scaled = [&](const Vector3& row) {
        Vector3 r(row.x(), row.y(), row.z() / characteristicLength);
        return Vector3(r / r.norm());
    };
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const double vn = scaled(normalRow(contacts[i])).dot(V_s);
        const double vt = scaled(tangentRow(contacts[i])).dot(V_s);
        const ContactState s = mode[i];
        bool ok = true;
        switch (s) {
            case ContactState::kSeparate:
                ok = vn > bound;
                break;
            case ContactState::kFixed:
                ok = std::abs(vn) <= bound && std::abs(vt) <= bound;
                break;
            case ContactState::kRightSlide:
                ok = std::abs(vn) <= bound && vt > bound;
                break;
            case ContactState::kLeftSlide:
                ok = std::abs(vn) <= bound && vt < -bound;
                break;
        }
        if (!ok) {
            return ::testing::AssertionFailure() << "contact " << i << " of mode " << mode.toString() << ": v_n = " << vn
                                                 << ", v_t = " << vt << ", V = " << V.transpose();
        }
    }
    return ::testing::AssertionSuccess();
}

/// Strict-feasibility oracle (docs/mechanics.md 4.3(a) and 4.7): mode m is feasible iff
/// {a_i.V = 0 contacting, b_i.V = 0 fixed, s b_i.V >= 1 sliding, a_i.V >= 1 separate} is feasible
/// (homogeneity turns the strict inequalities into ">= 1"), decided by min 1/2|V|^2 under them.
bool oracleFeasible(const std::vector<Contact>& contacts, const ContactMode& mode, ActiveSetQpSolver& solver) {
    std::vector<Vector3> equalities, inequalities;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
        const Vector3 a = unitNormalRow(contacts[i]);
        const Vector3 b = unitTangentRow(contacts[i]);
        switch (mode[i]) {
            case ContactState::kSeparate:
                inequalities.push_back(a);
                break;
            case ContactState::kFixed:
                equalities.push_back(a);
                equalities.push_back(b);
                break;
            case ContactState::kRightSlide:
                equalities.push_back(a);
                inequalities.push_back(b);
                break;
            case ContactState::kLeftSlide:
                equalities.push_back(a);
                inequalities.push_back(-b);
                break;
        }
    }
    QpProblem qp;
    qp.H = MatrixX::Identity(3, 3);
    qp.g = VectorX::Zero(3);
    qp.A_E.resize(static_cast<Eigen::Index>(equalities.size()), 3);
    qp.b_E = VectorX::Zero(static_cast<Eigen::Index>(equalities.size()));
    for (std::size_t k = 0; k < equalities.size(); ++k) qp.A_E.row(static_cast<Eigen::Index>(k)) = equalities[k];
    qp.A_I.resize(static_cast<Eigen::Index>(inequalities.size()), 3);
    qp.b_I = VectorX::Ones(static_cast<Eigen::Index>(inequalities.size()));
    for (std::size_t k = 0; k < inequalities.size(); ++k) {
        qp.A_I.row(static_cast<Eigen::Index>(k)) = inequalities[k];
    }
    const QpResult& result = solver.solve(qp);
    EXPECT_TRUE(result.status == QpStatus::kOptimal || result.status == QpStatus::kInfeasible)
        << "unexpected QP status " << qpStatusName(result.status) << " for mode " << mode.toString();
    return result.optimal();
}

/// Every mode in {f, s, l, r}^n that the oracle finds feasible.
std::set<std::string> bruteForceModes(const std::vector<Contact>& contacts) {
    ActiveSetQpSolver solver;
    const std::string letters = "fslr";
    std::set<std::string> modes;
    const std::size_t n = contacts.size();
    std::size_t total = 1;
    for (std::size_t i = 0; i < n; ++i) total *= letters.size();
    for (std::size_t code = 0; code < total; ++code) {
        std::string candidate(n, 'f');
        std::size_t rest = code;
        for (std::size_t i = 0; i < n; ++i) {
            candidate[i] = letters[rest % letters.size()];
            rest /= letters.size();
        }
        if (oracleFeasible(contacts, ContactMode::fromString(candidate), solver)) modes.insert(candidate);
    }
    return modes;
}

/// Random instances, n in [1, 5]; odd seeds are integer points in {-1, 0, 1}^2 with axis-aligned
/// normals (forcing duplicates, collinear and antiparallel contacts), even seeds generic.
std::vector<Contact> randomInstance(std::mt19937& rng, bool degenerate) {
    std::uniform_int_distribution<int> count(1, 5);
    const int n = count(rng);
    std::vector<Contact> contacts;
    if (degenerate) {
        std::uniform_int_distribution<int> coordinate(-1, 1);
        std::uniform_int_distribution<int> direction(0, 3);
        const Vector2 axes[4] = {Vector2(1, 0), Vector2(0, 1), Vector2(-1, 0), Vector2(0, -1)};
        for (int i = 0; i < n; ++i) {
            const Vector2& normal = axes[direction(rng)];
            contacts.push_back(makeContact(coordinate(rng), coordinate(rng), normal.x(), normal.y()));
        }
    } else {
        std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
        std::uniform_real_distribution<double> angle(-kPi, kPi);
        for (int i = 0; i < n; ++i) {
            const double phi = angle(rng);
            contacts.push_back(makeContact(coordinate(rng), coordinate(rng), std::cos(phi), std::sin(phi)));
        }
    }
    return contacts;
}

std::string permuteLetters(const std::string& letters, const std::vector<std::size_t>& permutation) {
    // Contact k of the permuted list is contact permutation[k] of the original.
    std::string out(letters.size(), '?');
    for (std::size_t k = 0; k < permutation.size(); ++k) out[k] = letters[permutation[k]];
    return out;
}

std::string swapRightLeft(const std::string& letters) {
    std::string out = letters;
    for (char& c : out) {
        if (c == 'r') {
            c = 'l';
        } else if (c == 'l') {
            c = 'r';
        }
    }
    return out;
}

TEST(ModeEnumeration, ContactRowsMatchWorkedNumbers) {
    // docs/mechanics.md 3: p = (-1, -0.5), n = (0, 1) gives a = (0, 1, -1) and b = (1, 0, 0.5).
    const Contact c = makeContact(-1, -0.5, 0, 1);
    EXPECT_TRUE(test::matricesNear(normalRow(c), Vector3(0, 1, -1), 1e-15));
    EXPECT_TRUE(test::matricesNear(tangentRow(c), Vector3(1, 0, 0.5), 1e-15));
}

TEST(ModeEnumeration, ContactRowsGiveMaterialPointVelocity) {
    // v_n = n . u(p) and v_t = t . u(p) with u(p) = v + omega J p (docs/mechanics.md 1.1, 1.3).
    const Contact c = makeContact(0.3, -0.7, 0.6, 0.8);
    const Twist2 V(0.2, -1.1, 0.9);
    const Vector2 u = V.head<2>() + V.z() * perpendicular(c.point);
    EXPECT_NEAR(normalRow(c).dot(V), c.normal.dot(u), 1e-14);
    EXPECT_NEAR(tangentRow(c).dot(V), contactTangent(c.normal).dot(u), 1e-14);
}

TEST(ModeEnumeration, WorkedExamplesGiveExactSets) {
    for (const WorkedExample& example : workedExamples()) {
        SCOPED_TRACE(example.id);
        const std::vector<EnumeratedMode> modes = enumerateContactModes(example.contacts);
        EXPECT_EQ(modeSet(modes), splitModes(example.modes));
        EXPECT_EQ(modes.size(), splitModes(example.modes).size()) << "a mode was emitted twice";
    }
}

TEST(ModeEnumeration, OutputIsSortedByLetters) {
    for (const WorkedExample& example : workedExamples()) {
        SCOPED_TRACE(example.id);
        const std::vector<EnumeratedMode> modes = enumerateContactModes(example.contacts);
        for (std::size_t k = 1; k < modes.size(); ++k) {
            EXPECT_LT(modes[k - 1].mode.toString(), modes[k].mode.toString());
        }
    }
}

TEST(ModeEnumeration, WorkedExampleWitnessesRealiseTheirModes) {
    for (const WorkedExample& example : workedExamples()) {
        SCOPED_TRACE(example.id);
        for (const EnumeratedMode& m : enumerateContactModes(example.contacts)) {
            EXPECT_TRUE(witnessRealises(example.contacts, m.mode, m.witness, 1.0, 1e-9));
            EXPECT_EQ(classifyTwist(example.contacts, m.witness), m.mode);
        }
    }
}

TEST(ModeEnumeration, WitnessesAreInOriginalTwistUnits) {
    // With l = 0.2 the enumeration works on (v_x, v_y, l omega); the returned witnesses must realise
    // their modes for the unscaled rows a = (n; p x n), b = (t; p x t). E2's "fs" pivots about the
    // left corner (-1, -1/2): a rotation with omega != 0 and v = -omega J p, so v_x = -omega / 2.
    const std::vector<Contact> contacts = workedExamples()[2].contacts;
    ModeEnumerationParameters parameters;
    parameters.characteristicLength = 0.2;
    bool sawPivot = false;
    for (const EnumeratedMode& m : enumerateContactModes(contacts, parameters)) {
        EXPECT_TRUE(witnessRealises(contacts, m.mode, m.witness, 1.0, 1e-9)) << m.mode.toString();
        EXPECT_EQ(classifyTwist(contacts, m.witness), m.mode);
        if (m.mode.toString() == "fs") {
            sawPivot = true;
            EXPECT_NEAR(normalRow(contacts[0]).dot(m.witness), 0.0, 1e-12);
            EXPECT_NEAR(tangentRow(contacts[0]).dot(m.witness), 0.0, 1e-12);
            EXPECT_GT(m.witness.z(), 0.0);  // counter-clockwise lifts the right corner
            EXPECT_NEAR(m.witness.x(), -0.5 * m.witness.z(), 1e-12);
            EXPECT_NEAR(m.witness.y(), m.witness.z(), 1e-12);
        }
    }
    EXPECT_TRUE(sawPivot);
}

TEST(ModeEnumeration, SetDoesNotDependOnCharacteristicLength) {
    for (const WorkedExample& example : workedExamples()) {
        SCOPED_TRACE(example.id);
        for (double length : {0.05, 0.3, 7.0}) {
            ModeEnumerationParameters parameters;
            parameters.characteristicLength = length;
            EXPECT_EQ(enumerateSet(example.contacts, parameters), splitModes(example.modes)) << "l = " << length;
        }
    }
}

TEST(ModeEnumeration, NoContactsGivesOneEmptyMode) {
    const std::vector<EnumeratedMode> modes = enumerateContactModes({});
    ASSERT_EQ(modes.size(), 1u);
    EXPECT_TRUE(modes[0].mode.empty());
    EXPECT_TRUE(test::matricesNear(modes[0].witness, Twist2::Zero(), 0.0));
}

TEST(ModeEnumeration, AllFixedIsAlwaysPresentWithZeroWitness) {
    // xi = 0 realises all-fixed for every contact set (docs/mechanics.md 4.1).
    for (const WorkedExample& example : workedExamples()) {
        const std::vector<EnumeratedMode> modes = enumerateContactModes(example.contacts);
        const std::string allFixed(example.contacts.size(), 'f');
        const auto it = std::find_if(modes.begin(), modes.end(),
                                     [&](const EnumeratedMode& m) { return m.mode.toString() == allFixed; });
        ASSERT_NE(it, modes.end()) << example.id;
        EXPECT_TRUE(test::matricesNear(it->witness, Twist2::Zero(), 0.0)) << example.id;
    }
}

TEST(ModeEnumeration, MatchesBruteForceOracleOnRandomAndDegenerateInstances) {
    // The sets of ENUM2D and of the 4^n strict-feasibility oracle agree exactly (docs/mechanics.md
    // 4.6 reports the same for 400 instances); every witness realises its mode.
    std::mt19937 rng(20210521);
    constexpr int kInstances = 400;
    for (int instance = 0; instance < kInstances; ++instance) {
        const std::vector<Contact> contacts = randomInstance(rng, instance % 2 == 1);
        SCOPED_TRACE("instance " + std::to_string(instance) + ", n = " + std::to_string(contacts.size()));
        const std::vector<EnumeratedMode> modes = enumerateContactModes(contacts);
        EXPECT_EQ(modeSet(modes), bruteForceModes(contacts));
        for (const EnumeratedMode& m : modes) EXPECT_TRUE(witnessRealises(contacts, m.mode, m.witness, 1.0, 1e-9));
    }
}

TEST(ModeEnumeration, OracleAgreesOnWorkedExamples) {
    for (const WorkedExample& example : workedExamples()) {
        SCOPED_TRACE(example.id);
        EXPECT_EQ(bruteForceModes(example.contacts), splitModes(example.modes));
    }
}

TEST(ModeEnumeration, RigidTransformLeavesSetUnchanged) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> offset(-3.0, 3.0);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::vector<std::vector<Contact>> instances;
    for (const WorkedExample& example : workedExamples()) instances.push_back(example.contacts);
    for (int k = 0; k < 40; ++k) instances.push_back(randomInstance(rng, k % 2 == 1));
    for (std::size_t k = 0; k < instances.size(); ++k) {
        const Pose2 X(offset(rng), offset(rng), angle(rng));
        std::vector<Contact> moved;
        for (const Contact& c : instances[k]) moved.push_back(toWorldFrame(c, X));
        EXPECT_EQ(enumerateSet(moved), enumerateSet(instances[k])) << "instance " << k;
    }
}

TEST(ModeEnumeration, PermutingContactsPermutesLetters) {
    std::mt19937 rng(11);
    std::vector<std::vector<Contact>> instances;
    for (const WorkedExample& example : workedExamples()) instances.push_back(example.contacts);
    for (int k = 0; k < 40; ++k) instances.push_back(randomInstance(rng, k % 2 == 1));
    for (std::size_t k = 0; k < instances.size(); ++k) {
        const std::vector<Contact>& contacts = instances[k];
        std::vector<std::size_t> permutation(contacts.size());
        std::iota(permutation.begin(), permutation.end(), 0);
        std::shuffle(permutation.begin(), permutation.end(), rng);
        std::vector<Contact> permuted;
        for (std::size_t index : permutation) permuted.push_back(contacts[index]);
        std::set<std::string> expected;
        for (const std::string& letters : enumerateSet(contacts)) expected.insert(permuteLetters(letters, permutation));
        EXPECT_EQ(enumerateSet(permuted), expected) << "instance " << k;
    }
}

TEST(ModeEnumeration, MirroringSwapsRightAndLeft) {
    // x -> -x maps t = (n_y, -n_x) to minus the mirrored contact's tangent, so r <-> l.
    std::mt19937 rng(13);
    std::vector<std::vector<Contact>> instances;
    for (const WorkedExample& example : workedExamples()) instances.push_back(example.contacts);
    for (int k = 0; k < 40; ++k) instances.push_back(randomInstance(rng, k % 2 == 1));
    for (std::size_t k = 0; k < instances.size(); ++k) {
        std::vector<Contact> mirrored;
        for (const Contact& c : instances[k]) {
            mirrored.push_back(makeContact(-c.point.x(), c.point.y(), -c.normal.x(), c.normal.y()));
        }
        std::set<std::string> expected;
        for (const std::string& letters : enumerateSet(instances[k])) expected.insert(swapRightLeft(letters));
        EXPECT_EQ(enumerateSet(mirrored), expected) << "instance " << k;
    }
}

TEST(ModeEnumeration, DuplicatingAContactDuplicatesItsLetter) {
    std::mt19937 rng(17);
    std::vector<std::vector<Contact>> instances;
    for (const WorkedExample& example : workedExamples()) instances.push_back(example.contacts);
    for (int k = 0; k < 40; ++k) instances.push_back(randomInstance(rng, k % 2 == 1));
    for (std::size_t k = 0; k < instances.size(); ++k) {
        const std::vector<Contact>& contacts = instances[k];
        std::uniform_int_distribution<std::size_t> pick(0, contacts.size() - 1);
        const std::size_t duplicated = pick(rng);
        std::vector<Contact> extended = contacts;
        extended.push_back(contacts[duplicated]);
        std::set<std::string> expected;
        for (const std::string& letters : enumerateSet(contacts)) expected.insert(letters + letters[duplicated]);
        const std::vector<EnumeratedMode> modes = enumerateContactModes(extended);
        EXPECT_EQ(modeSet(modes), expected) << "instance " << k;
        for (const EnumeratedMode& m : modes) EXPECT_TRUE(witnessRealises(extended, m.mode, m.witness, 1.0, 1e-9));
    }
}

TEST(ModeEnumeration, NearDuplicatesWithinDeduplicationToleranceShareLetters) {
    // E7 with the second copy moved by 3e-5 m and its normal turned by 3e-5 rad: still one contact.
    std::vector<Contact> contacts = {makeContact(0, -1, 0, 1),
                                     makeContact(3e-5, -1, std::sin(3e-5), std::cos(3e-5))};
    EXPECT_EQ(enumerateSet(contacts), splitModes("ff ll rr ss"));
}

TEST(ModeEnumeration, NoisyNormalsGiveTheSameSetWithLooseTolerance) {
    // Normals rotated by +-1e-8 rad; with tolerance 1e-6 the sets equal the exact ones (4.7, item 5).
    std::mt19937 rng(19);
    std::uniform_int_distribution<int> sign(0, 1);
    ModeEnumerationParameters parameters;
    parameters.tolerance = 1e-6;
    for (const WorkedExample& example : workedExamples()) {
        SCOPED_TRACE(example.id);
        for (int trial = 0; trial < 5; ++trial) {
            std::vector<Contact> noisy;
            for (const Contact& c : example.contacts) {
                const double delta = sign(rng) == 1 ? 1e-8 : -1e-8;
                const double phi = std::atan2(c.normal.y(), c.normal.x()) + delta;
                noisy.push_back(makeContact(c.point.x(), c.point.y(), std::cos(phi), std::sin(phi)));
            }
            const std::vector<EnumeratedMode> modes = enumerateContactModes(noisy, parameters);
            EXPECT_EQ(modeSet(modes), splitModes(example.modes)) << "trial " << trial;
            for (const EnumeratedMode& m : modes) {
                EXPECT_TRUE(witnessRealises(noisy, m.mode, m.witness, 1.0, 1e-6)) << m.mode.toString();
            }
        }
    }
}

TEST(ModeEnumeration, ScalingGeometryWithCharacteristicLengthKeepsSet) {
    std::mt19937 rng(23);
    for (int k = 0; k < 30; ++k) {
        const std::vector<Contact> contacts = randomInstance(rng, k % 2 == 1);
        std::vector<Contact> scaled;
        for (const Contact& c : contacts) scaled.push_back(makeContact(40 * c.point.x(), 40 * c.point.y(),
                                                                       c.normal.x(), c.normal.y()));
        ModeEnumerationParameters parameters;
        parameters.characteristicLength = 40.0;
        EXPECT_EQ(enumerateSet(scaled, parameters), enumerateSet(contacts)) << "instance " << k;
    }
}

TEST(ModeEnumeration, ClassifyTwistOnFloorContact) {
    // Floor contact below the origin (E1): +x is right-slide, -x left-slide, +y separate, rotation
    // about the contact point fixed, zero twist fixed.
    const std::vector<Contact> contacts = {makeContact(0, -1, 0, 1)};
    EXPECT_EQ(classifyTwist(contacts, Twist2(1, 0, 0)).toString(), "r");
    EXPECT_EQ(classifyTwist(contacts, Twist2(-1, 0, 0)).toString(), "l");
    EXPECT_EQ(classifyTwist(contacts, Twist2(0, 1, 0)).toString(), "s");
    EXPECT_EQ(classifyTwist(contacts, Twist2(0, -1, 0)).toString(), "f");  // penetrating: v_t = 0
    EXPECT_EQ(classifyTwist(contacts, Twist2(-2, 0, 2)).toString(), "f");  // v = -omega J p, p = (0, -1)
    EXPECT_EQ(classifyTwist(contacts, Twist2::Zero()).toString(), "f");
}

TEST(ModeEnumeration, ClassifyTwistToleranceIsRelativeToTwistNorm) {
    // v_n = 1e-4 is noise next to v_t = 1e6 (ratio 1e-10 < 1e-9), but a clear separation at v_t = 1.
    const std::vector<Contact> contacts = {makeContact(0, -1, 0, 1)};
    EXPECT_EQ(classifyTwist(contacts, Twist2(1e6, 1e-4, 0)).toString(), "r");
    EXPECT_EQ(classifyTwist(contacts, Twist2(1, 1e-4, 0)).toString(), "s");
    EXPECT_EQ(classifyTwist(contacts, Twist2(1e-12, 0, 0)).toString(), "r");
}

TEST(ModeEnumeration, ClassifyTwistTreatsNearDuplicateContactsAsTheEnumerationDoes) {
    // A block on a floor, its left corner contact detected twice, the copy 5e-5 m to the right
    // (within the 1e-4 m duplicate tolerance). The enumeration merges the two: 10 modes of the two
    // distinct contacts (E2), the copy sharing the corner's letter. The pivot about the corner
    // (witness of "fsf") lifts the copy by 5e-5 |omega|: classified contact by contact, that read
    // "fss", a mode the enumeration does not list. classifyTwist must name the enumerated mode.
    const std::vector<Contact> contacts = {makeContact(-1, -1, 0, 1), makeContact(1, -1, 0, 1),
                                           makeContact(-1 + 5e-5, -1, 0, 1)};
    const std::vector<EnumeratedMode> modes = enumerateContactModes(contacts);
    ASSERT_EQ(modes.size(), 10u);
    for (const EnumeratedMode& m : modes) {
        EXPECT_EQ(m.mode[0], m.mode[2]) << m.mode.toString();
        EXPECT_EQ(classifyTwist(contacts, m.witness), m.mode) << m.mode.toString();
    }
    EXPECT_EQ(classifyTwist(contacts, Twist2(-1, 1, 1)).toString(), "fsf");
}

TEST(ModeEnumeration, WitnessesOfNearDuplicatedContactSetsClassifyAsTheirModes) {
    // Random contacts on a unit square, each duplicated with an offset below the 1e-4 duplicate
    // tolerance in point and normal: the witness of every enumerated mode classifies as that mode.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> offset(-3e-5, 3e-5);
    for (int instance = 0; instance < 200; ++instance) {
        std::vector<Contact> contacts;
        for (int k = 0; k < 3; ++k) {
            const double angle = kPi * unit(rng);
            const Vector2 p(unit(rng), unit(rng));
            contacts.push_back(makeContact(p.x(), p.y(), std::cos(angle), std::sin(angle)));
            const double twinAngle = angle + offset(rng);
            contacts.push_back(makeContact(p.x() + offset(rng), p.y() + offset(rng), std::cos(twinAngle),
                                           std::sin(twinAngle)));
        }
        for (const EnumeratedMode& m : enumerateContactModes(contacts)) {
            EXPECT_EQ(classifyTwist(contacts, m.witness), m.mode) << "instance " << instance << ": " << m.mode.toString();
        }
    }
}

TEST(ModeEnumeration, ClassifyTwistOfEmptyContactsIsEmpty) {
    EXPECT_TRUE(classifyTwist({}, Twist2(1, 2, 3)).empty());
}

TEST(ModeEnumeration, RejectsBadParametersAndContacts) {
    const std::vector<Contact> contacts = {makeContact(0, -1, 0, 1)};
    ModeEnumerationParameters parameters;
    parameters.characteristicLength = 0.0;
    CMGP_EXPECT_THROW_WITH(enumerateContactModes(contacts, parameters), "characteristicLength");
    CMGP_EXPECT_THROW_WITH(classifyTwist(contacts, Twist2::Zero(), parameters), "characteristicLength");
    parameters = {};
    parameters.tolerance = -1.0;
    CMGP_EXPECT_THROW_WITH(enumerateContactModes(contacts, parameters), "tolerance");
    Contact zeroNormal;
    zeroNormal.normal = Vector2::Zero();
    CMGP_EXPECT_THROW_WITH(enumerateContactModes({zeroNormal}), "contact 0 has a zero normal");
    Contact notFinite;
    notFinite.point = Vector2(std::nan(""), 0.0);
    CMGP_EXPECT_THROW_WITH(enumerateContactModes({contacts[0], notFinite}), "contact 1");
    CMGP_EXPECT_THROW_WITH(classifyTwist(contacts, Twist2(std::nan(""), 0, 0)), "not finite");
}

}  // namespace
}  // namespace cmgp
