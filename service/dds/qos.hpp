// Quality-of-service settings, built the way the topics' table states them:
// Qos().reliable().transient_local().keep_last(64).
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <string>
#include <vector>

namespace saycan::service::dds {

class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  ~Qos() { dds_delete_qos(qos_); }
  Qos(const Qos& other) : qos_(dds_create_qos()) { dds_copy_qos(qos_, other.qos_); }
  Qos& operator=(const Qos& other) {
    dds_copy_qos(qos_, other.qos_);
    return *this;
  }

  // A writer blocks up to `max_blocking` when its history is full of unacknowledged samples.
  Qos& reliable(dds_duration_t max_blocking = DDS_SECS(1)) {
    dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, max_blocking);
    return *this;
  }
  Qos& volatile_() {
    dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
    return *this;
  }
  // A late-joining reader receives what the writer still holds.
  Qos& transient_local() {
    dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
    return *this;
  }
  // The last `depth` samples of each instance (key). A transient-local writer hands late
  // joiners what its durability-service history keeps, so that is set to the same depth.
  Qos& keep_last(std::int32_t depth) {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
    dds_qset_durability_service(qos_, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
    return *this;
  }
  // Nothing is dropped: a reliable writer waits for the readers instead.
  Qos& keep_all() {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
    return *this;
  }

  // A name-value property; a participant's "dds.sec.*" ones configure DDS Security for it.
  Qos& property(const std::string& name, const std::string& value) {
    dds_qset_prop(qos_, name.c_str(), value.c_str());
    return *this;
  }
  // The partitions of a publisher or subscriber (a writer's or reader's are its parent's).
  Qos& partitions(const std::vector<std::string>& names) {
    std::vector<const char*> c_names;
    for (const auto& n : names) c_names.push_back(n.c_str());
    dds_qset_partition(qos_, static_cast<std::uint32_t>(c_names.size()), c_names.data());
    return *this;
  }

  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

}  // namespace saycan::service::dds
