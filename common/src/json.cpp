#include "rcac/common/json.hpp"

#include "rcac/common/decimal.hpp"

#include <cmath>
#include <set>
#include <vector>

namespace rcac {
namespace {

using json = nlohmann::json;

// Where in the document the parser is, as a dotted path, so that errors the parser raises inside a
// value (number overflow: 1e999) can name the key, and so that duplicate keys can be rejected.
struct PathTracker {
  struct Frame {
    bool array;
    size_t index = 0;  ///< array: elements completed so far, i.e. the index of the current one
    std::string key;   ///< object: the current key
    std::set<std::string> keys;
  };
  std::vector<Frame> frames;

  std::string path() const {
    std::string p;
    for (const Frame& f : frames) {
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
  void element_done() {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  }
};

// nlohmann's what() after its "[json.exception.<kind>.<id>] " prefix.
std::string without_prefix(const std::string& what) {
  const auto end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

}  // namespace

json parse_json_strict(const std::string& text, const std::string& field_if_unknown) {
  PathTracker tracker;
  json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: tracker.frames.push_back({false, 0, {}, {}}); break;
      case json::parse_event_t::array_start: tracker.frames.push_back({true, 0, {}, {}}); break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        tracker.frames.pop_back();
        tracker.element_done();
        break;
      case json::parse_event_t::key: {
        auto& frame = tracker.frames.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second) throw InputError(tracker.path(), "duplicate key");
        break;
      }
      case json::parse_event_t::value: tracker.element_done(); break;
    }
    return true;
  };
  try {
    return json::parse(text, cb);
  } catch (const json::parse_error& e) {
    // "parse error at line L, column C: <what the parser expected>"
    throw JsonSyntaxError(field_if_unknown,
                          "invalid JSON at byte " + std::to_string(e.byte) + ": " + without_prefix(e.what()), e.byte);
  } catch (const json::out_of_range& e) {
    // Number overflow (e.g. 1e999): valid JSON syntax, but not a finite double.
    const std::string p = tracker.path();
    throw InputError(p.empty() ? field_if_unknown : p, "expected a finite number (" + without_prefix(e.what()) + ")");
  } catch (const json::exception& e) {
    throw InputError(field_if_unknown, e.what());
  }
}

json json_number(double x) {
  if (std::isfinite(x)) return x;
  return non_finite_text(std::isnan(x), x < 0);
}

}  // namespace rcac
