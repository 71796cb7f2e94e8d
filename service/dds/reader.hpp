// A data reader of one topic.
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/loan.hpp"
#include "service/dds/participant.hpp"
#include "service/dds/qos.hpp"
#include "service/dds/topic.hpp"

#include <cstddef>
#include <utility>

namespace saycan::service::dds {

template <class Sample> class Reader : public Entity {
 public:
  // `parent`: a participant, or a subscriber whose partitions it takes.
  Reader(const Entity& parent, const Topic<Sample>& topic, const Qos& qos)
      : Entity(dds_create_reader(parent.handle(), topic.handle(), qos.get(), nullptr),
               "cannot create a reader of " + topic.name()) {}

  // Takes every sample there is and calls each(sample, info) for those with data, in the
  // order DDS gives them (info.publication_handle says which writer wrote it), and
  // gone(sample) when an instance lost its last writer or was disposed (then only the sample's
  // key fields are set). Returns how many samples had data. The samples live only during the
  // call.
  template <class Each, class Gone> std::size_t take_with_info(Each&& each, Gone&& gone) const {
    std::size_t handled = 0;
    for (;;) {
      Loan<Sample> loan(handle());
      for (std::size_t i = 0; i < loan.size(); ++i) {
        const auto& info = loan.info(i);
        if (info.valid_data) {
          each(loan.sample(i), info);
          ++handled;
        } else if (info.instance_state != DDS_IST_ALIVE) {
          gone(loan.sample(i));
        }
      }
      if (loan.size() < Loan<Sample>::capacity()) return handled;
    }
  }
  template <class Each> std::size_t take_with_info(Each&& each) const {
    return take_with_info(std::forward<Each>(each), [](const Sample&) {});
  }
  // The same without the info.
  template <class Each, class Gone> std::size_t take(Each&& each, Gone&& gone) const {
    return take_with_info([&](const Sample& sample, const dds_sample_info_t&) { each(sample); },
                          std::forward<Gone>(gone));
  }
  template <class Each> std::size_t take(Each&& each) const {
    return take(std::forward<Each>(each), [](const Sample&) {});
  }
};

}  // namespace saycan::service::dds
