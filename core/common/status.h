// Status and StatusOr<T>: the error type every core function returns, so that
// a failure can cross the DDS wire as data and never kill the server.
#pragma once

#include <cstdlib>
#include <iostream>
#include <optional>
#include <ostream>
#include <string>
#include <utility>

namespace aeromu {

/// Closed set of failure codes; idl/aeromu.idl mirrors it one to one.
enum class StatusCode {
  kOk = 0,
  kInvalidArgument,    ///< Bad input: model file, options, request field.
  kFailedPrecondition, ///< Valid input that the operation cannot use (e.g. unstable nominal system).
  kNumericalIssue,     ///< Singular / indefinite matrix, factorisation failure.
  kNotConverged,       ///< An iteration hit its limit.
  kOutOfRange,         ///< A query outside a table or a search range.
  kCancelled,
  kDeadlineExceeded,
  kUnavailable,        ///< No server, server busy.
  kInternal,           ///< A bug or an unexpected exception.
};

const char* StatusCodeName(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  std::string ToString() const;

  friend bool operator==(const Status&, const Status&) = default;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

std::ostream& operator<<(std::ostream& os, const Status& status);

inline Status InvalidArgument(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
inline Status FailedPrecondition(std::string m) { return {StatusCode::kFailedPrecondition, std::move(m)}; }
inline Status NumericalIssue(std::string m) { return {StatusCode::kNumericalIssue, std::move(m)}; }
inline Status NotConverged(std::string m) { return {StatusCode::kNotConverged, std::move(m)}; }
inline Status OutOfRange(std::string m) { return {StatusCode::kOutOfRange, std::move(m)}; }
inline Status Cancelled(std::string m) { return {StatusCode::kCancelled, std::move(m)}; }
inline Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

/// A value or the Status that explains why there is none (abseil's shape).
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(const T& value) : value_(value) {}             // NOLINT: implicit by design
  StatusOr(T&& value) : value_(std::move(value)) {}       // NOLINT
  StatusOr(Status status) : status_(std::move(status)) {  // NOLINT
    if (status_.ok()) status_ = Status(StatusCode::kInternal, "StatusOr built from an OK status");
  }

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }

  const T& value() const& { CheckOk(); return *value_; }
  T& value() & { CheckOk(); return *value_; }
  T&& value() && { CheckOk(); return std::move(*value_); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  void CheckOk() const {
    if (!ok()) {
      std::cerr << "StatusOr::value() on an error: " << status_ << std::endl;
      std::abort();
    }
  }
  Status status_;
  std::optional<T> value_;
};

}  // namespace aeromu

#define AEROMU_CONCAT_INNER(a, b) a##b
#define AEROMU_CONCAT(a, b) AEROMU_CONCAT_INNER(a, b)

/// Returns from the enclosing function if `expr` (a Status) is not OK.
#define AEROMU_RETURN_IF_ERROR(expr)                  \
  do {                                                \
    ::aeromu::Status aeromu_status_ = (expr);         \
    if (!aeromu_status_.ok()) return aeromu_status_;  \
  } while (0)

#define AEROMU_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                                 \
  if (!tmp.ok()) return tmp.status();                \
  lhs = std::move(tmp).value()

/// `AEROMU_ASSIGN_OR_RETURN(auto x, F());` binds the value or returns the error.
#define AEROMU_ASSIGN_OR_RETURN(lhs, expr) \
  AEROMU_ASSIGN_OR_RETURN_IMPL(AEROMU_CONCAT(aeromu_statusor_, __LINE__), lhs, expr)

/// Aborts with a message on a broken invariant (a bug, not bad input).
#define AEROMU_CHECK(cond)                                                             \
  do {                                                                                 \
    if (!(cond)) {                                                                     \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << std::endl; \
      std::abort();                                                                    \
    }                                                                                  \
  } while (0)
