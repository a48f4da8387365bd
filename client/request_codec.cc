#include "client/request_codec.h"

#include "server/convert.h"

namespace aeromu::client::internal {

StatusOr<jobs::JobRequest> FromWireRequest(const wire::JobRequestValue& value) {
  return service::ToJobRequest(value);
}

StatusOr<wire::JobRequestValue> ToWireRequest(const jobs::JobRequest& request) {
  return service::ToWireRequest(request, wire::RequestHeaderValue{}, wire::ChunkInfoValue{});
}

}  // namespace aeromu::client::internal
