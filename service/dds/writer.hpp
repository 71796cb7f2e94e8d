// A data writer of one topic. Samples are C structs whose strings and sequences may point at
// the caller's memory: DDS serialises them during write and keeps nothing of them.
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/participant.hpp"
#include "service/dds/qos.hpp"
#include "service/dds/topic.hpp"

#include <chrono>

namespace saycan::service::dds {

template <class Sample> class Writer : public Entity {
 public:
  // `parent`: a participant, or a publisher whose partitions it takes.
  Writer(const Entity& parent, const Topic<Sample>& topic, const Qos& qos)
      : Entity(dds_create_writer(parent.handle(), topic.handle(), qos.get(), nullptr),
               "cannot create a writer of " + topic.name()),
        topic_(topic.name()) {}

  void write(const Sample& sample) const { check(dds_write(handle(), &sample), "cannot write to " + topic_); }

  // Forgets the instance (key) of `sample`: a transient-local writer no longer hands it to
  // late joiners.
  void unregister(const Sample& sample) const {
    check(dds_unregister_instance(handle(), &sample), "cannot unregister an instance of " + topic_);
  }

  // How many readers are matched now.
  int matched_readers() const {
    dds_publication_matched_status_t status{};
    check(dds_get_publication_matched_status(handle(), &status), "cannot query the readers of " + topic_);
    return static_cast<int>(status.current_count);
  }

  // Waits until every matched reader acknowledged what was written; false on timeout.
  bool wait_for_acks(std::chrono::nanoseconds timeout) const {
    return dds_wait_for_acks(handle(), static_cast<dds_duration_t>(timeout.count())) == DDS_RETCODE_OK;
  }

 private:
  std::string topic_;
};

}  // namespace saycan::service::dds
