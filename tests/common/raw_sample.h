// Samples put on the wire as raw serialised bytes: what a foreign or hostile peer
// can send, for the tests of the reader's guard (idl/wire/cdr_guard.h).
#pragma once

#include <chrono>
#include <thread>
#include <vector>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "core/common/status.h"
#include "idl/wire/wire.h"

namespace aeromu::testing {

/// The sertype of the request topic (Cyclone 0.10 has no public call for it): `own`,
/// written by `writer`, read back serialised by a reader of our own on `parent`
/// (bounded wait).
inline StatusOr<const ddsi_sertype*> TopicSertype(const wire::Entity& parent,
                                                  const wire::Topic<wire::JobRequestValue>& topic,
                                                  wire::Writer<wire::JobRequestValue>& writer,
                                                  const wire::JobRequestValue& own) {
  AEROMU_ASSIGN_OR_RETURN(auto probe, wire::Reader<wire::JobRequestValue>::Create(parent, topic,
                                                                                 wire::JobRequestReaderQos()));
  AEROMU_RETURN_IF_ERROR(writer.Write(own));
  ddsi_serdata* sample = nullptr;
  dds_sample_info_t info;
  for (int i = 0; i < 500 && dds_takecdr(probe.handle(), &sample, 1, &info, DDS_ANY_STATE) <= 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (!sample) return Status(StatusCode::kDeadlineExceeded, "TopicSertype: our own sample never came back");
  const ddsi_sertype* type = sample->type;  // the topic's, outlives the sample
  ddsi_serdata_unref(sample);
  return type;
}

/// `bytes` (a 4-byte encapsulation header, then the CDR body) as Cyclone's receive
/// path makes a sample of them; kInvalidArgument if Cyclone refuses them itself.
inline StatusOr<ddsi_serdata*> SerdataOf(const ddsi_sertype* type, const std::vector<unsigned char>& bytes) {
  ddsrt_iovec_t iov;
  iov.iov_base = const_cast<unsigned char*>(bytes.data());
  iov.iov_len = bytes.size();
  ddsi_serdata* d = ddsi_serdata_from_ser_iov(type, SDK_DATA, 1, &iov, bytes.size());
  if (!d) return Status(StatusCode::kInvalidArgument, "Cyclone refuses these bytes itself");
  return d;
}

/// Publishes `bytes` through `writer` as they are.
inline Status WriteSerialised(wire::Writer<wire::JobRequestValue>& writer, const ddsi_sertype* type, const std::vector<unsigned char>& bytes) {
  AEROMU_ASSIGN_OR_RETURN(ddsi_serdata* d, SerdataOf(type, bytes));
  const dds_return_t rc = dds_writecdr(writer.handle(), d);  // takes the reference
  return rc == DDS_RETCODE_OK ? Status::Ok() : Status(StatusCode::kInternal, "dds_writecdr failed");
}

}  // namespace aeromu::testing
