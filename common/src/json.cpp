#include "rcac/common/json.hpp"

#include "rcac/common/decimal.hpp"

#include <cmath>
#include <vector>

namespace rcac {
namespace {

using json = nlohmann::json;

// nlohmann's what() after its "[json.exception.<kind>.<id>] " prefix.
std::string without_prefix(const std::string& what) {
  const auto end = what.find("] ");
  return end == std::string::npos ? what : what.substr(end + 2);
}

// The DOM of the text, built from nlohmann's SAX events (as its own DOM parser does), that also
// rejects a duplicate key and names where a parse error happened. The containers being built are
// the path: an object frame's current key, an array frame's index (the size of the array, less
// one for a frame whose current element is itself a container being built).
class StrictDomBuilder {
 public:
  StrictDomBuilder(json& root, const std::string& field_if_unknown) : root_(root), field_if_unknown_(field_if_unknown) {}

  bool null() { return add(nullptr); }
  bool boolean(bool v) { return add(v); }
  bool number_integer(json::number_integer_t v) { return add(v); }
  bool number_unsigned(json::number_unsigned_t v) { return add(v); }
  bool number_float(json::number_float_t v, const std::string&) { return add(v); }
  bool string(std::string& v) { return add(std::move(v)); }
  bool binary(json::binary_t& v) { return add(json::binary(std::move(v))); }
  bool start_object(std::size_t) { return open(json::value_t::object); }
  bool start_array(std::size_t) { return open(json::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    Frame& f = frames_.back();
    f.key = k;
    const auto [slot, added] = f.value->get_ref<json::object_t&>().emplace(k, nullptr);  // one lookup
    if (!added) throw InputError(path(), "duplicate key");
    f.slot = &slot->second;
    return true;
  }
  bool parse_error(std::size_t byte, const std::string&, const nlohmann::detail::exception& e) {
    // Malformed text, "parse error at line L, column C: <what the parser expected>"
    if (e.id >= 100 && e.id < 200)
      throw JsonSyntaxError(field_if_unknown_, "invalid JSON at byte " + std::to_string(byte) + ": " + without_prefix(e.what()),
                            byte);
    // Number overflow (e.g. 1e999): valid JSON syntax, but not a finite double.
    if (e.id >= 400 && e.id < 500) {
      const std::string p = path();
      throw InputError(p.empty() ? field_if_unknown_ : p, "expected a finite number (" + without_prefix(e.what()) + ")");
    }
    throw InputError(field_if_unknown_, e.what());
  }

 private:
  struct Frame {
    json* value;           ///< the object or array being built
    std::string key;       ///< object: the current key
    json* slot = nullptr;  ///< object: the current key's value
  };

  // Puts v where the next value goes: the root, the end of the array, or the current key's slot.
  // Returns where it is (an array's elements do not move while a child frame is open: nothing
  // else is added to that array until the child closes).
  json* place(json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& f = frames_.back();
    if (f.value->is_array()) {
      f.value->get_ref<json::array_t&>().push_back(std::move(v));
      return &f.value->get_ref<json::array_t&>().back();
    }
    *f.slot = std::move(v);
    return f.slot;
  }
  bool add(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json::value_t t) {
    frames_.push_back({place(json(t)), {}, nullptr});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.value->is_array()) {
        const std::size_t n = f.value->size();
        p += "[" + std::to_string(i + 1 < frames_.size() ? n - 1 : n) + "]";
      } else if (!f.key.empty()) {
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p;
  }

  json& root_;
  const std::string& field_if_unknown_;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_json_strict(const std::string& text, const std::string& field_if_unknown) {
  json root;
  StrictDomBuilder builder(root, field_if_unknown);
  json::sax_parse(text, &builder);  // strict: text after the value is a parse error
  return root;
}

json json_number(double x) {
  if (std::isfinite(x)) return x;
  return non_finite_text(std::isnan(x), x < 0);
}

}  // namespace rcac
