// The result type of every platform call that the operating system may refuse
// (real-time scheduling, memory locking, systemd notification). C++20 has no
// std::expected, so this is a small one: a value or an Error whose message says
// what was refused, why, and what the operator can do about it, so that the
// caller can choose to degrade or to refuse to start.
//
// Errors in the caller's own configuration that are found at construction
// (a zero period, a histogram with no bins) throw std::invalid_argument
// instead: they are bugs or bad files, not conditions of the machine.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace lauv::platform {

/// What kind of refusal, so callers can branch without parsing the message.
enum class ErrorCode {
  kPermissionDenied,  ///< the system forbids it for this process (capability, rlimit)
  kInvalidArgument,   ///< the request itself is out of range (priority, CPU, name)
  kResourceLimit,     ///< allowed in principle, but a limit is too small (ENOMEM, EAGAIN)
  kSystemError,       ///< any other failure of a system call
};

/// A refusal: `message` is a complete sentence for the operator's log.
struct Error {
  ErrorCode code = ErrorCode::kSystemError;
  int sys_errno = 0;  ///< the errno behind it, 0 if none
  std::string message;
};

/// Either a T or an Error.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const noexcept { return v_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }

  /// The value; throws std::bad_variant_access if this holds an Error.
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  /// The error; throws std::bad_variant_access if this holds a value.
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// Success or an Error, for calls that return nothing.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit by design

  bool ok() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  /// The error; meaningful only when !ok().
  const Error& error() const noexcept { return error_; }

 private:
  Error error_{};
  bool ok_ = true;
};

using Status = Result<void>;

}  // namespace lauv::platform
