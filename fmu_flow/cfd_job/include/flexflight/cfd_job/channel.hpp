#pragma once
// The wire between a Flow FMU with cfd_ranks > 1 and its CFD job (flexflight-cfd --serve):
// length-prefixed messages over a Unix-domain stream socket. A frame is a 16-byte header
// (magic "FFCJ", message type, payload length; native byte order: both ends run on one machine)
// and the payload. Every read and write waits with poll(), up to a timeout, calling a check
// at least once a second (the client asks there whether the job is still alive); end of file,
// a short frame, a broken connection and a timeout are errors that say which message was being
// read or written and what happened. No MPI and no FMI here.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ff::cfd_job {

enum class MessageType : std::uint32_t {
  // requests (FMU -> job)
  Init = 1,
  Steady = 2,
  Step = 3,
  WriteVtk = 4,
  Save = 5,
  Restore = 6,
  Quit = 7,
  // replies (job -> FMU)
  Loads = 101,
  Cells = 102,
  State = 103,
  Ok = 104,
  Error = 105,
};

/// "init", "steady", ..., "error"; "unknown (<code>)" for any other code.
[[nodiscard]] std::string message_name(MessageType type);

struct Message {
  MessageType type = MessageType::Ok;
  std::vector<char> payload;
};

/// Any failure of the wire (the message names the operation and the cause).
class ChannelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// The other end closed the connection between two messages.
class ChannelClosed : public ChannelError {
 public:
  using ChannelError::ChannelError;
};
/// Nothing (or not all of a message) arrived within the timeout.
class ChannelTimeout : public ChannelError {
 public:
  using ChannelError::ChannelError;
};

/// Called while waiting, at least once a second; may throw to abandon the wait.
using WaitCheck = std::function<void()>;

/// An owned file descriptor (closed by the destructor).
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd();
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  [[nodiscard]] int get() const { return fd_; }
  [[nodiscard]] bool valid() const { return fd_ >= 0; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void reset();

 private:
  int fd_ = -1;
};

/// A listening Unix-domain stream socket bound to `path` (which must not exist yet).
[[nodiscard]] UniqueFd listen_unix(const std::filesystem::path& path);
/// The first connection on `listener`, waiting at most timeout_s seconds (< 0: no limit).
[[nodiscard]] UniqueFd accept_unix(const UniqueFd& listener, double timeout_s,
                                   const WaitCheck& check = {});
/// A connection to the socket at `path`.
[[nodiscard]] UniqueFd connect_unix(const std::filesystem::path& path);

/// One end of a connection: whole messages in, whole messages out.
class Channel {
 public:
  explicit Channel(UniqueFd fd) : fd_(std::move(fd)) {}

  /// Writes the whole message within timeout_s seconds (< 0: no limit).
  void send(const Message& message, double timeout_s, const WaitCheck& check = {});
  /// Reads one whole message within timeout_s seconds (< 0: no limit). ChannelClosed when the
  /// other end closed the connection before the message began.
  [[nodiscard]] Message receive(double timeout_s, const WaitCheck& check = {});

  /// Largest payload accepted (a corrupt length is refused, not allocated).
  static constexpr std::uint64_t kMaxPayload = std::uint64_t{1} << 36;

 private:
  UniqueFd fd_;
};

}  // namespace ff::cfd_job
