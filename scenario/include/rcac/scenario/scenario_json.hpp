// Scenario files: a Scenario as a JSON object, read strictly (docs/SCENARIO_FORMAT.md).
//
// The JSON keys are the Scenario members' names: the common part's and the system part's, side by
// side in one object, with "system" naming the system (scenario/src/scenario_json.cpp and each
// system's fields() hold the tables). Reading starts from a built-in scenario ("base",
// default "nominal") and applies the keys given; anything unknown, mistyped, non-finite or out of
// range is an InputError naming the dotted path of the offending key (e.g. "wheels[2].alpha_kgm2"),
// and validate() then checks the physics. No JSON input makes these functions crash.
#pragma once

#include "rcac/scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rcac {

/// Every field of s. Doubles are written in shortest round-trip form, so
/// scenario_from_json(scenario_to_json(s)) reproduces s bit for bit.
nlohmann::json scenario_to_json(const Scenario& s);

/// Strict reader: builtin_scenario(j["base"]) (default "nominal"), then every key of j; then validate().
Scenario scenario_from_json(const nlohmann::json& j);

/// As scenario_from_json, but without a "base" key the keys are applied to *start (when not null)
/// instead of nominal: list elements and objects given in part keep start's other values.
Scenario scenario_from_json_onto(const nlohmann::json& j, const Scenario* start);

/// Parses JSON text (rejecting duplicate keys) and reads it with scenario_from_json.
/// Malformed text → InputError("scenario", "invalid JSON at byte N: ...").
Scenario scenario_from_json_text(const std::string& text);

/// A built-in scenario name, or the path of a JSON scenario file.
Scenario load_scenario(const std::string& name_or_path);

/// One `--set KEY=VALUE`: KEY a dotted path as in the JSON ("wheels[0].spin_rad_s",
/// "options.covariance_update", "J_B_kgm2[0][1]"), VALUE parsed as JSON, or taken as a JSON string if
/// it does not parse. An object or a list of objects given as VALUE merges with the current values
/// (e.g. wheels[0]={"mass_kg":0.002} changes only the mass). The result is read back with
/// scenario_from_json_onto, so all checks apply.
void apply_override(Scenario& s, const std::string& key_eq_value);

/// Several `--set`s applied together and validated once, so that changes which are only valid
/// together (e.g. sample_time_s with duration_s, or plant=thrusters with wheels=[]) can be made.
/// On error s is unchanged.
void apply_overrides(Scenario& s, const std::vector<std::string>& key_eq_values);

}  // namespace rcac
