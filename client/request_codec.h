// The client's use of the request conversions of server/convert.h: one place
// to adapt if those change.
#pragma once

#include "core/common/status.h"
#include "idl/wire/values.h"
#include "server/jobs/job.h"

namespace aeromu::client::internal {

StatusOr<jobs::JobRequest> FromWireRequest(const wire::JobRequestValue& value);
/// Header and chunk are left for the caller to fill in.
StatusOr<wire::JobRequestValue> ToWireRequest(const jobs::JobRequest& request);

}  // namespace aeromu::client::internal
