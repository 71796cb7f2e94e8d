// What a reader knows of the writer of a sample it took (by the sample's publication handle):
// the writer's participant and partitions, from discovery. Under DDS Security both are
// authenticated: the first six bytes of a participant's GUID are derived from the SHA-256 of its
// certificate's subject name, and the handshake refuses a peer whose GUID does not match its
// certificate; a writer's partitions were checked against its permissions when it matched.
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace saycan::service::dds {

struct Publication {
  // The same for every participant of one identity, whichever process it is in.
  std::array<std::uint8_t, 6> identity{};
  std::vector<std::string> partitions;
};

// None when the writer is no longer matched (it went away before its sample was read).
inline std::optional<Publication> matched_publication(dds_entity_t reader, dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, publication);
  if (endpoint == nullptr) return std::nullopt;
  Publication p;
  for (std::size_t i = 0; i < p.identity.size(); ++i) p.identity[i] = endpoint->participant_key.v[i];
  uint32_t n = 0;
  char** names = nullptr;
  if (endpoint->qos != nullptr && dds_qget_partition(endpoint->qos, &n, &names)) {
    for (uint32_t i = 0; i < n; ++i) {
      p.partitions.emplace_back(names[i]);
      dds_free(names[i]);
    }
    dds_free(names);
  }
  dds_builtintopic_free_endpoint(endpoint);
  return p;
}

}  // namespace saycan::service::dds
