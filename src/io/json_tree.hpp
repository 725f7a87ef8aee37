// nlohmann::json values taken down without allocating: summary.json is built with them.
#pragma once

#include <utility>

#include <nlohmann/json.hpp>

namespace undex {

/// Empties `j` from its leaves up, so that no array or object is destroyed with children.
/// nlohmann::json 3.11 allocates when it destroys a non-empty array or object (it moves
/// the children onto a std::vector first, against deep recursion), in a noexcept
/// destructor: an allocation that fails there ends the program. One destroyed empty
/// allocates nothing. Through the containers themselves: a value whose construction a
/// failed allocation interrupted is an array or object without one (get_ptr gives null).
inline void dismantle(nlohmann::json& j) noexcept {
  if (auto* array = j.get_ptr<nlohmann::json::array_t*>(); array != nullptr) {
    while (!array->empty()) {
      dismantle(array->back());
      array->pop_back();
    }
  } else if (auto* object = j.get_ptr<nlohmann::json::object_t*>(); object != nullptr) {
    while (!object->empty()) {
      const auto first = object->begin();
      dismantle(first->second);
      object->erase(first);
    }
  }
}

/// A JSON value dismantled when it goes out of scope, an exception passing or not. Fill
/// it with operator[] and push_back(std::move(...)), not with initializer lists of
/// arrays or objects: nlohmann::json destroys the temporaries those make with their
/// children. And make every array and object with nlohmann::json::array() or object()
/// before filling it, never from a null value: nlohmann::json 3.11's operator[] and
/// push_back turn a null into a container by setting its type first, so a failed
/// allocation leaves an object without a map, which its destructor dereferences.
struct JsonTree {
  nlohmann::json value;

  JsonTree() = default;
  explicit JsonTree(nlohmann::json j) : value(std::move(j)) {}
  JsonTree(const JsonTree&) = delete;
  JsonTree& operator=(const JsonTree&) = delete;
  ~JsonTree() { dismantle(value); }
};

}  // namespace undex
