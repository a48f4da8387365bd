// The one place where Cyclone DDS return codes become aeromu::Status, plus the
// hook through which the wire layer reports failures it cannot return (in
// destructors). Nothing in idl/wire throws.
#pragma once

#include <dds/dds.h>

#include <functional>
#include <string_view>

#include "core/common/status.h"

namespace aeromu::wire {

/// Maps a Cyclone return code to the closed StatusCode set:
/// TIMEOUT → kDeadlineExceeded; BAD_PARAMETER, INCONSISTENT_POLICY → kInvalidArgument;
/// PRECONDITION_NOT_MET, ILLEGAL_OPERATION, ALREADY_DELETED, IMMUTABLE_POLICY,
/// UNSUPPORTED, NOT_ALLOWED_BY_SECURITY, NOT_ENABLED → kFailedPrecondition;
/// OUT_OF_RESOURCES → kUnavailable; NO_DATA → kOutOfRange; anything else → kInternal.
StatusCode DdsReturnToStatusCode(dds_return_t rc);

/// Status for a Cyclone call: OK if `rc >= 0` (entity handles and counts are
/// positive), else "<context>: <dds_strretcode(rc)> (rc <n>)" with the mapped code.
Status DdsStatus(dds_return_t rc, std::string_view context);

/// Receives failures that cannot be returned (a failed dds_delete in a destructor).
/// The default hook writes one line to stderr. Thread-safe; pass nullptr to restore it.
using LogHook = std::function<void(const Status&)>;
void SetLogHook(LogHook hook);
void LogError(const Status& status);

}  // namespace aeromu::wire
