#include "idl/wire/dds_error.h"

#include <iostream>
#include <mutex>
#include <string>
#include <utility>

namespace aeromu::wire {

StatusCode DdsReturnToStatusCode(dds_return_t rc) {
  switch (rc) {
    case DDS_RETCODE_OK: return StatusCode::kOk;
    case DDS_RETCODE_TIMEOUT: return StatusCode::kDeadlineExceeded;
    case DDS_RETCODE_BAD_PARAMETER:
    case DDS_RETCODE_INCONSISTENT_POLICY: return StatusCode::kInvalidArgument;
    case DDS_RETCODE_PRECONDITION_NOT_MET:
    case DDS_RETCODE_ILLEGAL_OPERATION:
    case DDS_RETCODE_ALREADY_DELETED:
    case DDS_RETCODE_IMMUTABLE_POLICY:
    case DDS_RETCODE_UNSUPPORTED:
    case DDS_RETCODE_NOT_ALLOWED_BY_SECURITY:
    case DDS_RETCODE_NOT_ENABLED: return StatusCode::kFailedPrecondition;
    case DDS_RETCODE_OUT_OF_RESOURCES: return StatusCode::kUnavailable;
    case DDS_RETCODE_NO_DATA: return StatusCode::kOutOfRange;
    default: return StatusCode::kInternal;
  }
}

Status DdsStatus(dds_return_t rc, std::string_view context) {
  if (rc >= 0) return Status::Ok();
  std::string message(context);
  message += ": ";
  message += dds_strretcode(rc);
  message += " (rc ";
  message += std::to_string(rc);
  message += ")";
  return Status(DdsReturnToStatusCode(rc), std::move(message));
}

namespace {
std::mutex& HookMutex() {
  static std::mutex mu;
  return mu;
}
LogHook& Hook() {  // Guarded by HookMutex().
  static LogHook hook;
  return hook;
}
}  // namespace

void SetLogHook(LogHook hook) {
  std::lock_guard<std::mutex> lock(HookMutex());
  Hook() = std::move(hook);
}

void LogError(const Status& status) {
  LogHook hook;
  {
    std::lock_guard<std::mutex> lock(HookMutex());
    hook = Hook();
  }
  if (hook) {
    hook(status);
  } else {
    std::cerr << "aeromu::wire: " << status << std::endl;
  }
}

}  // namespace aeromu::wire
