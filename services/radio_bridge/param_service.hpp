#pragma once
// The radio bridge's side of `pogo param` and `pogo log list`: each vehicle's table of params and log variables on
// pogo/radio/params (latched, republished when a value changes), and the tools' reads and writes from
// pogo/radio/param_request, handed to the vehicle's telemetry client and answered on pogo/reply once the vehicle has
// answered (a repeat of a request in progress waits for that answer; a repeat of one answered gets it again).

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "pogo/dds/endpoints.hpp"
#include "pogo/dds/topics.hpp"
#include "pogo/graph/ids.hpp"
#include "pogo/radio_bridge/telemetry_client.hpp"
#include "pogo/service/replies.hpp"
#include "pogo/service/service.hpp"

namespace pogo::radio_bridge {

class ParamService {
 public:
  using ClientOf = std::function<TelemetryClient*(graph::VehicleId)>;
  using Send = std::function<void(graph::VehicleId, const std::vector<crtp::Packet>&)>;

  explicit ParamService(service::ServiceContext& ctx);

  /// The tools' requests since the last call, to their vehicles' clients (or refused: no such vehicle, no telemetry).
  void take_requests(std::int64_t now_ns, const ClientOf& client_of, const Send& send);
  /// A vehicle's answers and, once it streams, its table when it changed.
  void after(graph::VehicleId id, TelemetryClient& client, std::int64_t now_ns);

 private:
  service::ServiceContext& ctx_;
  dds::Reader<msg::ParamRequestPubSubType> requests_;
  dds::Writer<msg::VehicleParamsPubSubType> tables_;
  service::Replier replies_;
  std::map<std::uint64_t, service::Request> in_progress_;
  std::uint64_t unnumbered_ = 0;  ///< keys for requests without an id
};

}  // namespace pogo::radio_bridge
