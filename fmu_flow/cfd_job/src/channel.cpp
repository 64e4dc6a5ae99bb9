#include <flexflight/cfd_job/channel.hpp>

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

namespace ff::cfd_job {
namespace {

constexpr std::uint32_t kMagic = 0x4A434646;  // "FFCJ" in little-endian byte order
using Clock = std::chrono::steady_clock;

struct Header {
  std::uint32_t magic;
  std::uint32_t type;
  std::uint64_t length;
};
static_assert(sizeof(Header) == 16);

std::string errno_text(int error) { return std::strerror(error); }

std::string seconds_text(double s) {
  std::string t = std::to_string(s);
  t.erase(t.find_last_not_of('0') + 1);
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t + " s";
}

// Waits until fd is ready for `events` or the deadline passes (nullopt: no deadline), calling
// check at least once a second. Throws ChannelTimeout naming `what`.
void wait_ready(int fd, short events, std::optional<Clock::time_point> deadline, double timeout_s,
                const WaitCheck& check, const std::string& what) {
  for (;;) {
    int slice_ms = 1000;
    if (deadline) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now());
      if (left.count() <= 0)
        throw ChannelTimeout("nothing within " + seconds_text(timeout_s) + " while " + what);
      slice_ms = static_cast<int>(std::min<long long>(slice_ms, left.count() + 1));
    }
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, slice_ms);
    if (n < 0 && errno != EINTR) throw ChannelError(what + ": poll failed: " + errno_text(errno));
    if (n > 0) return;  // ready, or hung up/error: the read or write says which
    if (check) check();
  }
}

std::optional<Clock::time_point> deadline_of(double timeout_s) {
  if (timeout_s < 0) return std::nullopt;
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
}

// Reads exactly n bytes. at_boundary: end of file before the first byte is ChannelClosed.
void read_all(int fd, char* data, std::size_t n, std::optional<Clock::time_point> deadline,
              double timeout_s, const WaitCheck& check, const std::string& what, bool at_boundary) {
  std::size_t got = 0;
  while (got < n) {
    wait_ready(fd, POLLIN, deadline, timeout_s, check, "reading " + what);
    const ssize_t r = ::recv(fd, data + got, n - got, 0);
    if (r < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw ChannelError("reading " + what + ": " + errno_text(errno));
    }
    if (r == 0) {
      if (at_boundary && got == 0)
        throw ChannelClosed("connection closed by the other end (reading " + what + ")");
      throw ChannelError("connection closed after " + std::to_string(got) + " of " +
                         std::to_string(n) + " bytes of " + what + " (short message)");
    }
    got += static_cast<std::size_t>(r);
  }
}

void write_all(int fd, const char* data, std::size_t n, std::optional<Clock::time_point> deadline,
               double timeout_s, const WaitCheck& check, const std::string& what) {
  std::size_t put = 0;
  while (put < n) {
    wait_ready(fd, POLLOUT, deadline, timeout_s, check, "writing " + what);
    const ssize_t r = ::send(fd, data + put, n - put, MSG_NOSIGNAL);
    if (r < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw ChannelError("writing " + what + " (" + std::to_string(put) + " of " +
                         std::to_string(n) + " bytes sent): " + errno_text(errno));
    }
    put += static_cast<std::size_t>(r);
  }
}

sockaddr_un address_of(const std::filesystem::path& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  const std::string s = path.string();
  if (s.size() >= sizeof(a.sun_path))
    throw ChannelError("socket path " + s + " is longer than the " +
                       std::to_string(sizeof(a.sun_path) - 1) + " characters a Unix socket allows");
  std::memcpy(a.sun_path, s.c_str(), s.size() + 1);
  return a;
}

UniqueFd stream_socket() {
  UniqueFd fd(::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!fd.valid()) throw ChannelError("socket(AF_UNIX) failed: " + errno_text(errno));
  return fd;
}

}  // namespace

std::string message_name(MessageType type) {
  switch (type) {
    case MessageType::Init:
      return "init";
    case MessageType::Steady:
      return "steady";
    case MessageType::Step:
      return "step";
    case MessageType::WriteVtk:
      return "write_vtk";
    case MessageType::Save:
      return "save";
    case MessageType::Restore:
      return "restore";
    case MessageType::Quit:
      return "quit";
    case MessageType::Loads:
      return "loads";
    case MessageType::Cells:
      return "cells";
    case MessageType::State:
      return "state";
    case MessageType::Ok:
      return "ok";
    case MessageType::Error:
      return "error";
  }
  return "unknown (" + std::to_string(static_cast<std::uint32_t>(type)) + ")";
}

UniqueFd::~UniqueFd() { reset(); }

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    reset();
    fd_ = other.release();
  }
  return *this;
}

void UniqueFd::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

UniqueFd listen_unix(const std::filesystem::path& path) {
  const sockaddr_un a = address_of(path);
  UniqueFd fd = stream_socket();
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
    throw ChannelError("bind(" + path.string() + ") failed: " + errno_text(errno));
  if (::listen(fd.get(), 1) != 0)
    throw ChannelError("listen(" + path.string() + ") failed: " + errno_text(errno));
  return fd;
}

UniqueFd accept_unix(const UniqueFd& listener, double timeout_s, const WaitCheck& check) {
  wait_ready(listener.get(), POLLIN, deadline_of(timeout_s), timeout_s, check,
             "waiting for the connection");
  UniqueFd fd(::accept4(listener.get(), nullptr, nullptr, SOCK_CLOEXEC));
  if (!fd.valid()) throw ChannelError("accept failed: " + errno_text(errno));
  return fd;
}

UniqueFd connect_unix(const std::filesystem::path& path) {
  const sockaddr_un a = address_of(path);
  UniqueFd fd = stream_socket();
  int r = 0;
  do {
    r = ::connect(fd.get(), reinterpret_cast<const sockaddr*>(&a), sizeof a);
  } while (r != 0 && errno == EINTR);
  if (r != 0) throw ChannelError("connect(" + path.string() + ") failed: " + errno_text(errno));
  return fd;
}

void Channel::send(const Message& message, double timeout_s, const WaitCheck& check) {
  const std::string what = "message '" + message_name(message.type) + "' (" +
                           std::to_string(message.payload.size()) + " bytes)";
  const Header h{kMagic, static_cast<std::uint32_t>(message.type), message.payload.size()};
  const auto deadline = deadline_of(timeout_s);
  write_all(fd_.get(), reinterpret_cast<const char*>(&h), sizeof h, deadline, timeout_s, check,
            what);
  write_all(fd_.get(), message.payload.data(), message.payload.size(), deadline, timeout_s, check,
            what);
}

Message Channel::receive(double timeout_s, const WaitCheck& check) {
  const auto deadline = deadline_of(timeout_s);
  Header h{};
  read_all(fd_.get(), reinterpret_cast<char*>(&h), sizeof h, deadline, timeout_s, check,
           "a message header", true);
  if (h.magic != kMagic)
    throw ChannelError(
        "message header with a wrong magic number (not a flexflight CFD job "
        "peer, or the stream lost its framing)");
  if (h.length > kMaxPayload)
    throw ChannelError("message '" + message_name(static_cast<MessageType>(h.type)) +
                       "' announces " + std::to_string(h.length) + " bytes, above the limit " +
                       std::to_string(kMaxPayload));
  Message m;
  m.type = static_cast<MessageType>(h.type);
  m.payload.resize(h.length);
  read_all(fd_.get(), m.payload.data(), m.payload.size(), deadline, timeout_s, check,
           "the payload of message '" + message_name(m.type) + "' (" + std::to_string(h.length) +
               " bytes)",
           false);
  return m;
}

}  // namespace ff::cfd_job
