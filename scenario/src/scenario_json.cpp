#include "rcac/scenario/scenario_json.hpp"

#include "rcac/scenario/schema.hpp"

#include "rcac/common/csv.hpp"   // trim
#include "rcac/common/io.hpp"
#include "rcac/common/json.hpp"  // parse_json_strict

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <utility>

namespace rcac {
namespace {

using json = nlohmann::json;

using schema::fail;
using schema::index_path;
using schema::member_path;
using Path = const std::string&;

// The common part's schema: one table for the reader, the writer and the documented key list.
const std::vector<schema::Field<Scenario>>& common_fields() {
  using S = Scenario;
  static const std::vector<schema::Field<S>> f = {
      {"name", [](const json& v, Path p, S& s) { s.name = schema::string_value(v, p); },
       [](const S& s) { return json(s.name); }},
      {"description", [](const json& v, Path p, S& s) { s.description = schema::string_value(v, p); },
       [](const S& s) { return json(s.description); }},
      {"system", [](const json& v, Path p, S& s) {
         if (schema::string_value(v, p) != system_name(s.system))
           fail(p, "is \"" + v.get<std::string>() + "\" but the base scenario is of system \"" + system_name(s.system) +
                       "\" (start from a base scenario of that system: \"base\": NAME)");
       },
       [](const S& s) { return json(system_name(s.system)); }},
      {"initial_attitude", [](const json& v, Path p, S& s) { schema::read_axis_angle(v, p, s.initial_attitude); },
       [](const S& s) { return schema::axis_angle_json(s.initial_attitude); }},
      {"initial_omega_rad_s", [](const json& v, Path p, S& s) { s.initial_omega_rad_s = schema::vec3(v, p); },
       [](const S& s) { return schema::vec_json(s.initial_omega_rad_s); }},
      {"command_attitude", [](const json& v, Path p, S& s) { schema::read_axis_angle(v, p, s.command_attitude); },
       [](const S& s) { return schema::axis_angle_json(s.command_attitude); }},
      {"command_rate",
       [](const json& v, Path p, S& s) { s.command_rate = schema::read_list(v, p, s.command_rate, schema::read_segment); },
       [](const S& s) {
         json a = json::array();
         for (const RateSegment& seg : s.command_rate) a.push_back(schema::segment_json(seg));
         return a;
       }},
      {"a", [](const json& v, Path p, S& s) { s.a = schema::vec3(v, p); }, [](const S& s) { return schema::vec_json(s.a); }},
      {"sample_time_s", [](const json& v, Path p, S& s) { s.sample_time_s = schema::number(v, p); },
       [](const S& s) { return json(s.sample_time_s); }},
      {"duration_s", [](const json& v, Path p, S& s) { s.duration_s = schema::number(v, p); },
       [](const S& s) { return json(s.duration_s); }},
      {"noise_seed", [](const json& v, Path p, S& s) { s.noise_seed = schema::uint64_value(v, p); },
       [](const S& s) { return json(s.noise_seed); }},
      {"omega_divergence_bound_rad_s",
       [](const json& v, Path p, S& s) { s.omega_divergence_bound_rad_s = schema::number(v, p); },
       [](const S& s) { return json(s.omega_divergence_bound_rad_s); }},
      {"integrator_tolerance", [](const json& v, Path p, S& s) { s.integrator_tolerance = schema::number(v, p); },
       [](const S& s) { return json(s.integrator_tolerance); }},
  };
  return f;
}

// The keys of j applied to a starting scenario: builtin_scenario(j["base"]) if given, else
// *start if given (for --set, so that partial objects merge with the current values), else nominal.
// Each key belongs to the common part or to the scenario's system part; a key in neither is an
// error that names the nearest key of both.
// Keys renamed since format 1 (Θ, the RCAC parameters, is spelled Theta so that it cannot be read
// as θ, the gimbal angles): files and manifests written before keep reading.
const std::vector<std::pair<std::string, std::string>>& renamed_keys() {
  static const std::vector<std::pair<std::string, std::string>> r = {{"eta_theta", "eta_Theta"},
                                                                     {"options.theta_for_control", "options.Theta_for_control"}};
  return r;
}

json with_current_keys(json j) {
  for (const auto& [old_key, new_key] : renamed_keys()) {
    const size_t dot = old_key.find('.');
    json* obj = &j;
    std::string o = old_key, n = new_key;
    if (dot != std::string::npos) {
      if (!j.contains(old_key.substr(0, dot)) || !j[old_key.substr(0, dot)].is_object()) continue;
      obj = &j[old_key.substr(0, dot)];
      o = old_key.substr(dot + 1);
      n = new_key.substr(dot + 1);
    }
    if (!obj->contains(o)) continue;
    if (obj->contains(n)) fail(new_key, "given twice: as \"" + new_key + "\" and under its old name \"" + old_key + "\"");
    (*obj)[n] = (*obj)[o];
    obj->erase(o);
  }
  return j;
}

// Without "base", a file starts from the first built-in scenario of its "system", or from
// default_scenario_name() if it names no system.
std::string default_base(const json& j) {
  if (!j.contains("system")) return default_scenario_name();
  const std::string system = schema::string_value(j["system"], "system");
  std::string base;
  std::vector<std::string> known;
  for_each_system([&](const auto& tag) {
    known.push_back(system_name_of(tag));
    if (base.empty() && system == system_name_of(tag)) base = builtin_names(tag).front();
  });
  if (base.empty()) fail("system", "unknown system \"" + system + "\" (known: " + comma_list(known) + ")");
  return base;
}

Scenario read_scenario(const json& j_given, const Scenario* start) {
  if (!j_given.is_object()) fail("scenario", "expected a JSON object");
  const json j = with_current_keys(j_given);
  Scenario s;
  if (start && !j.contains("base")) {
    s = *start;
  } else {
    const std::string base = j.contains("base") ? schema::string_value(j["base"], "base") : default_base(j);
    try {
      s = builtin_scenario(base);
    } catch (const InputError& e) {
      fail("base", e.reason());
    }
  }
  std::visit(
      [&](auto& part) {
        const auto& system_fields = fields(part);
        const std::vector<std::string> common_keys = schema::keys(common_fields());
        const std::vector<std::string> system_keys = schema::keys(system_fields);
        std::vector<std::string> known = {"base"};
        known.insert(known.end(), common_keys.begin(), common_keys.end());
        known.insert(known.end(), system_keys.begin(), system_keys.end());
        if (const auto key = first_unknown_key(j, known)) schema::unknown_key(*key, *key, known);
        for (auto it = j.begin(); it != j.end(); ++it) {
          const std::string& key = it.key();
          if (key == "base") continue;  // applied above
          if (std::find(common_keys.begin(), common_keys.end(), key) != common_keys.end())
            schema::field_of(common_fields(), key).read(it.value(), key, s);
          else
            schema::field_of(system_fields, key).read(it.value(), key, part);
        }
      },
      s.system);
  validate(s);
  return s;
}

// Sets the value at a dotted path ("wheels[0].spin_rad_s", "J_B_kgm2[0][1]") of a complete scenario
// JSON. Only existing keys may be set; an array index may be one past the end (append).
void set_path(json& root, const std::string& key, json value) {
  json* cur = &root;
  std::string walked;
  size_t i = 0;
  if (key.empty()) fail("--set", "empty KEY");
  while (i < key.size()) {
    if (key[i] == '[') {
      const size_t close = key.find(']', i);
      const std::string digits = close == std::string::npos ? "" : key.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
        fail(key, "malformed index in KEY (expected [N])");
      const size_t index = std::stoul(digits);
      if (!cur->is_array()) fail(walked, "is not an array");
      if (index > cur->size())
        fail(index_path(walked, index), "index out of range (the array has " + std::to_string(cur->size()) +
                                            " elements; one past the end appends)");
      walked = index_path(walked, index);
      if (index == cur->size()) cur->push_back(json::object());
      cur = &(*cur)[index];
      i = close + 1;
    } else {
      if (key[i] == '.') {
        if (walked.empty()) fail(key, "malformed KEY");
        ++i;
      }
      const size_t end = key.find_first_of(".[", i);
      const std::string name = key.substr(i, end == std::string::npos ? std::string::npos : end - i);
      if (name.empty() || name.find(']') != std::string::npos) fail(key, "malformed KEY");
      walked = member_path(walked, name);
      if (!cur->is_object() || !cur->contains(name)) fail(walked, "unknown key");
      cur = &(*cur)[name];
      i = end == std::string::npos ? key.size() : end;
    }
  }
  *cur = std::move(value);
}

}  // namespace

nlohmann::json scenario_to_json(const Scenario& s) {
  json j = schema::write_object(common_fields(), s);
  std::visit([&](const auto& part) { j.update(schema::write_object(fields(part), part)); }, s.system);
  return j;
}

Scenario scenario_from_json(const nlohmann::json& j) { return scenario_from_json_onto(j, nullptr); }

Scenario scenario_from_json_onto(const nlohmann::json& j, const Scenario* start) {
  try {
    return read_scenario(j, start);
  } catch (const InputError&) {
    throw;
  } catch (const json::exception& e) {
    // Every access above is type-checked first; this is a guarantee, not an expected path.
    throw InputError("scenario", e.what());
  }
}

Scenario scenario_from_json_text(const std::string& text) {
  return scenario_from_json(parse_json_strict(text, "scenario"));
}

Scenario load_scenario(const std::string& name_or_path) {
  const auto names = builtin_scenario_names();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) return builtin_scenario(name_or_path);
  std::string text;
  try {
    text = read_text_file(name_or_path, "scenario");
  } catch (const InputError& e) {
    throw InputError("scenario", e.reason() + " (and it is not a built-in scenario: " + comma_list(names) + ")");
  }
  return scenario_from_json_text(text);
}

void apply_overrides(Scenario& s, const std::vector<std::string>& key_eq_values) {
  json j = scenario_to_json(s);
  for (const std::string& kv : key_eq_values) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) fail("--set", "expected KEY=VALUE, got \"" + kv + "\"");
    std::string key = trim(kv.substr(0, eq));
    for (const auto& [old_key, new_key] : renamed_keys())
      if (key == old_key) key = new_key;
    const std::string text = kv.substr(eq + 1);
    json value;
    try {
      value = parse_json_strict(text, key);
    } catch (const JsonSyntaxError& e) {
      // Not JSON: a bare word such as literal is the string "literal". Text that was meant as an
      // array, object or quoted string gets the syntax error instead.
      const std::string t = trim(text);
      if (!t.empty() && (t[0] == '[' || t[0] == '{' || t[0] == '"')) fail(key, e.reason());
      value = text;
    } catch (const InputError& e) {
      // Inside the value (e.g. "a=[1,2,1e999]"): prefix the key's path.
      const std::string& f = e.field();
      fail(f == key ? key : key + (f[0] == '[' ? "" : ".") + f, e.reason());
    }
    set_path(j, key, std::move(value));
  }
  s = scenario_from_json_onto(j, &s);
}

void apply_override(Scenario& s, const std::string& key_eq_value) { apply_overrides(s, {key_eq_value}); }

}  // namespace rcac
