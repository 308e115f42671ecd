// `rcac eval`: one JSON request on standard input → one JSON response on standard output.
#include "cli_internal.hpp"

#include "rcac/scenario/scenario_json.hpp"

#include <iostream>
#include <iterator>
#include <set>

namespace rcac::cli {
namespace {

/// A first pass over the request text that knows where it is: duplicate keys (which plain readers
/// silently resolve) and numbers that overflow a double are errors naming their path, e.g. "u[1]".
class CheckingSax : public nlohmann::json_sax<nlohmann::json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    value();
    frames_.push_back({false, -1, "", {}});
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    f.key = k;
    if (!f.keys.insert(k).second) throw InputError(path(), "duplicate key in the request");
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    value();
    frames_.push_back({true, -1, "", {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::json::exception& ex) override {
    if (ex.id == 406) {  // number overflow
      value();
      throw InputError(frames_.empty() ? "request" : path(), "expected a finite number, got " + last_token);
    }
    std::string what = ex.what();
    const auto at = what.find("parse error");
    throw InputError("request", "invalid JSON at byte " + std::to_string(position) + ": " +
                                    (at == std::string::npos ? what : what.substr(at)));
  }

 private:
  struct Frame {
    bool array;
    long index;
    std::string key;
    std::set<std::string> keys;
  };
  bool value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return true;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) p += "[" + std::to_string(f.index) + "]";
      else p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
  std::vector<Frame> frames_;
};

nlohmann::json parse_request(const std::string& text) {
  CheckingSax sax;
  nlohmann::json::sax_parse(text, &sax);
  return nlohmann::json::parse(text);
}

Scenario request_scenario(const nlohmann::json& rq) {
  const auto it = rq.find("scenario");
  if (it == rq.end()) return builtin_scenario("nominal");
  try {
    if (it->is_string()) return load_scenario(it->get<std::string>());
    if (it->is_object()) return scenario_from_json(*it);
  } catch (const InputError& e) {
    if (e.field() == "scenario") throw;
    throw InputError("scenario." + e.field(), e.reason());
  }
  throw InputError("scenario", "expected a built-in name, a file name or a scenario object, got " +
                                   std::string(it->type_name()));
}

}  // namespace

int cmd_eval(const EvalArgs& a) {
  std::string path = a.path, precision = a.precision;
  resolve_path_precision(path, precision, true);
  std::string text;
  if (a.request_file.empty() || a.request_file == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    if (std::cin.bad()) throw InputError("request", "cannot read standard input");
  } else {
    text = read_text_file(a.request_file, "request");
  }
  const nlohmann::json rq = parse_request(text);
  if (!rq.is_object()) throw InputError("request", "expected a JSON object, got " + std::string(rq.type_name()));
  const auto c = rq.find("component");
  if (c == rq.end()) throw InputError("component", "missing (one of plant, performance, rcac_step)");
  if (!c->is_string()) throw InputError("component", "expected a string (plant, performance, rcac_step)");
  const Scenario s = request_scenario(rq);
  nlohmann::json out = eval_engine(path, precision, rq, s);
  out["component"] = *c;
  out["path"] = path;
  out["precision"] = precision;
  if (rq.contains("id")) out["id"] = rq["id"];
  std::cout << out.dump() << "\n";
  std::cout.flush();
  return 0;
}

}  // namespace rcac::cli
