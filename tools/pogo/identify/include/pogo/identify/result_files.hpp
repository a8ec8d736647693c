#pragma once
// What `pogo identify` writes: identified.yaml, the plant parameter file with the identified values in it (in the
// file's own format and keys: pogo sim, pogo sweep and the emulator load it as they load the shipped one), and
// identified.json, per quantity its value, interval and whether the flights could tell it.

#include <string>

#include "pogo/identify/identification.hpp"
#include "pogo/sim/study_params.hpp"

namespace pogo::identify {

/// The assumed study with every identifiable quantity replaced; the others kept, each key's comment saying which.
std::string identified_yaml(const sim::QuadStudy& assumed, const Identification& id, const std::string& assumed_name);

std::string identified_json(const Identification& id, const std::string& assumed_name);

/// "pogo.spring_k_npm  401.2 +- 3.1 N/m" or "... not identifiable: reason", one line per quantity.
std::string summary_lines(const Identification& id);

}  // namespace pogo::identify
