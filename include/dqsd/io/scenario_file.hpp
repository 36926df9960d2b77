#pragma once
// Scenario files (YAML, docs/design.md §6 and the world issue): strict, projected to local metres.
#include <string>
#include <vector>

#include "dqsd/smooth/problem.hpp"

namespace dqsd::io {

/// Reads a scenario and its map (relative to the scenario file): the situation and the options of
/// every solving layer (smooth::Problem). Unknown keys, wrong types,
/// out-of-range or non-finite values, a missing map, a start whose hull touches land, shoal or a
/// restricted area, or a goal inside one, throw InputError naming the file, line, key and value.
smooth::Problem read_scenario(const std::string& path);

/// The loader every command, the bench and the Python module use: a name ending in .json is a
/// maritime-schema traffic situation (io/traffic_situation.hpp), any other a YAML scenario.
/// `notes`, if given, receives what the situation reader assumed (none for YAML).
smooth::Problem read_scenario(const std::string& path, std::vector<std::string>* notes);

/// The same from YAML text held in memory (a JSON document is YAML too: the Python binding's
/// dicts arrive this way). `source` names it in messages; `base_dir` resolves the map and ship
/// files the text names.
smooth::Problem read_scenario_text(const std::string& text, const std::string& source,
                                   const std::string& base_dir);

}  // namespace dqsd::io
