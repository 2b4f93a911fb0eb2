// ridgedem/run/instability_report.hpp — what went unstable and where, for the message of a run stopped as unstable
// (the ledger monitor; scripts/critical-step prints it for the first unstable probe). lib/MODEL.md §6.
#pragma once
#include <string>

#include "integrate/simulation.hpp"

namespace ridgedem::run {

/// The free particle with the largest kinetic energy relative to its bonded neighbours (or to the mean motion, without
/// beams) at the current state: its position, the rotational share of
/// that energy, its mass against the median free mass, its intact beams and touching contacts — a beam mode of
/// the lattice, a contact pair, or a small particle spinning read differently here — plus the spectral
/// estimate's limiting mode at this state. One line.
std::string instability_report(const integrate::Simulation& sim);

}  // namespace ridgedem::run
