// Enumeration time of contact-mode sets typical of the reference problems (object-frame contacts
// written by hand, docs/mechanics.md 4.6). Run with --benchmark_repetitions=N to get medians; the
// default below reports mean, median and standard deviation of 5 repetitions.

#include <benchmark/benchmark.h>

#include <vector>

#include "cmgp/modes/ModeEnumeration.h"

namespace {

constexpr int kRepetitions = 5;

cmgp::Contact makeContact(double px, double py, double nx, double ny) {
    cmgp::Contact c;
    c.point = cmgp::Vector2(px, py);
    c.normal = cmgp::Vector2(nx, ny).normalized();
    return c;
}

struct ContactSet {
    std::vector<cmgp::Contact> contacts;
    double characteristicLength{1.0};
};

// Problem 1: the 2 x 2 block flat on the table (E2-like, half-size 1).
ContactSet blockOnTable() { return {{makeContact(-1, -1, 0, 1), makeContact(1, -1, 0, 1)}, 1.0}; }

// Problem 3: the 0.78 x 2 object in the slot, on the floor and against the left wall (both
// bottom-left contacts present, as the detector reports a corner).
ContactSet slotFloorAndWall() {
    return {{makeContact(-0.39, -1, 0, 1), makeContact(0.39, -1, 0, 1), makeContact(-0.39, -1, 1, 0),
             makeContact(-0.39, 1, 1, 0)},
            1.0};
}

// Problem 3, three contacts: floor plus the top of the left wall.
ContactSet slotThreeContacts() {
    return {{makeContact(-0.39, -1, 0, 1), makeContact(0.39, -1, 0, 1), makeContact(-0.39, 1, 1, 0)}, 1.0};
}

// Problem 4: the unit block in the floor/cliff corner (E3 at half-size 0.5).
ContactSet cliffCorner() {
    return {{makeContact(-0.5, -0.5, 0, 1), makeContact(0.5, -0.5, 0, 1), makeContact(-0.5, -0.5, 1, 0),
             makeContact(-0.5, 0.5, 1, 0)},
            0.5};
}

// Problem 6: the T's bar pressed against the palm above it.
ContactSet tAgainstPalm() { return {{makeContact(-0.5, 0.5, 0, -1), makeContact(0.5, 0.5, 0, -1)}, 0.5}; }

// Six contacts: the slot object touching the floor and both walls at its four corners.
ContactSet slotSixContacts() {
    return {{makeContact(-0.39, -1, 0, 1), makeContact(0.39, -1, 0, 1), makeContact(-0.39, -1, 1, 0),
             makeContact(-0.39, 1, 1, 0), makeContact(0.39, -1, -1, 0), makeContact(0.39, 1, -1, 0)},
            1.0};
}

// Six generic contacts (no degeneracy): a rotated hexagon-like outline touching obstacles.
ContactSet genericSixContacts() {
    return {{makeContact(0.9, 0.1, -0.95, -0.31), makeContact(0.3, 0.85, -0.2, -0.98),
             makeContact(-0.6, 0.7, 0.77, -0.64), makeContact(-0.95, -0.2, 0.97, 0.24),
             makeContact(-0.4, -0.9, 0.37, 0.93), makeContact(0.5, -0.8, -0.6, 0.8)},
            1.0};
}

void runEnumeration(benchmark::State& state, const ContactSet& set) {
    cmgp::ModeEnumerationParameters parameters;
    parameters.characteristicLength = set.characteristicLength;
    std::size_t modes = 0;
    for (auto _ : state) {
        const std::vector<cmgp::EnumeratedMode> result = cmgp::enumerateContactModes(set.contacts, parameters);
        modes = result.size();
        benchmark::DoNotOptimize(result.data());
    }
    state.counters["contacts"] = static_cast<double>(set.contacts.size());
    state.counters["modes"] = static_cast<double>(modes);
}

void BM_Problem1BlockOnTable(benchmark::State& state) { runEnumeration(state, blockOnTable()); }
void BM_Problem3SlotThreeContacts(benchmark::State& state) { runEnumeration(state, slotThreeContacts()); }
void BM_Problem3SlotFloorAndWall(benchmark::State& state) { runEnumeration(state, slotFloorAndWall()); }
void BM_Problem4CliffCorner(benchmark::State& state) { runEnumeration(state, cliffCorner()); }
void BM_Problem6TAgainstPalm(benchmark::State& state) { runEnumeration(state, tAgainstPalm()); }
void BM_SlotSixContacts(benchmark::State& state) { runEnumeration(state, slotSixContacts()); }
void BM_GenericSixContacts(benchmark::State& state) { runEnumeration(state, genericSixContacts()); }

}  // namespace

BENCHMARK(BM_Problem1BlockOnTable)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_Problem3SlotThreeContacts)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_Problem3SlotFloorAndWall)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_Problem4CliffCorner)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_Problem6TAgainstPalm)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_SlotSixContacts)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_GenericSixContacts)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
