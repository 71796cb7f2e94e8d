// The owner of one Cyclone DDS entity handle: deleted with the object (and with it every
// entity created under it), moved but never copied.
#pragma once

#include "service/dds/error.hpp"

#include <dds/dds.h>

#include <string_view>
#include <utility>

namespace saycan::service::dds {

class Entity {
 public:
  // Takes the result of a dds_create_* call; a negative one throws naming `what`.
  Entity(dds_entity_t handle, std::string_view what) : handle_(check(handle, what)) {}
  ~Entity() {
    // Deleting an entity whose parent went first reports that it is gone already: nothing to do.
    if (handle_ > 0) dds_delete(handle_);
  }
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      if (handle_ > 0) dds_delete(handle_);
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t handle() const { return handle_; }

 private:
  dds_entity_t handle_;
};

}  // namespace saycan::service::dds
