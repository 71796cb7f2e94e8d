// Whether a participant joined with DDS Security, whichever way it was configured: its own
// dds.sec.* QoS properties, or the <Security> element of the domain's configuration
// (CYCLONEDDS_URI), which Cyclone applies to every participant that brings none. Either way
// the participant's built-in topic data carries the properties.
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/participant.hpp"

#include <dds/dds.h>
#include <dds/security/dds_security_api_defs.h>

#include <cstring>

namespace saycan::service::dds {

inline bool is_secured(const Participant& participant) {
  dds_guid_t self;
  check(dds_get_guid(participant.handle(), &self), "cannot get a participant's GUID");
  const Entity reader(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                      "cannot read the built-in participant topic");
  bool secured = false;
  for (;;) {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const auto n =
        check(dds_take(reader.handle(), samples, infos, 16, 16), "cannot read the built-in participant topic");
    for (int i = 0; i < n; ++i) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      char* value = nullptr;
      if (infos[i].valid_data && std::memcmp(&p->key, &self, sizeof self) == 0 &&
          dds_qget_prop(p->qos, DDS_SEC_PROP_AUTH_IDENTITY_CERT, &value)) {
        secured = true;
        dds_free(value);
      }
    }
    if (n > 0) dds_return_loan(reader.handle(), samples, n);
    if (n < 16) return secured;
  }
}

}  // namespace saycan::service::dds
