#include "rcac/engine/status.hpp"

#include <nlohmann/json.hpp>

#include <exception>
#include <new>
#include <stdexcept>

namespace rcac::engine {

Failure current_failure(const std::string& untyped_field) {
  try {
    throw;
  } catch (const VerifyError& e) {
    return {kExitGoldenFailed, e.field(), e.reason()};
  } catch (const InputError& e) {
    return {kExitBadInput, e.field(), e.reason()};
  } catch (const nlohmann::json::exception& e) {
    return {kExitBadInput, untyped_field, e.what()};
  } catch (const std::invalid_argument& e) {
    return {kExitBadInput, untyped_field, e.what()};
  } catch (const std::bad_alloc&) {
    return {kExitInternal, "memory", "out of memory"};
  } catch (const std::exception& e) {
    return {kExitInternal, "internal", e.what()};
  } catch (...) {
    return {kExitInternal, "internal", "unknown exception"};
  }
}

}  // namespace rcac::engine
