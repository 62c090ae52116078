#include "skinpose/util/isolated_call.h"

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>

#include <fmt/format.h>

#include "skinpose/util/byte_stream.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

/// What the child's reply starts with.
enum class Outcome : char { kResult, kIoError, kParseError, kInvalidInputError, kError, kOutOfMemory, kOtherException };

double positive_number(const char* variable, double fallback) {
  const char* text = std::getenv(variable);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (*end != '\0' || !(value > 0) || !std::isfinite(value)) {
    throw InvalidInputError(fmt::format("{}='{}': expected a positive number", variable, text));
  }
  return value;
}

/// Caps the address space at what the child inherited plus `budget`: the inherited mappings
/// (LibTorch, a loaded model, a sanitizer's shadow) are not the reader's to pay for.
void limit_memory(std::size_t budget) {
  std::size_t pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0) return;
  const rlim_t wanted = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + budget;
  if (limit.rlim_max != RLIM_INFINITY && wanted > limit.rlim_max) return;  // already tighter
  limit.rlim_cur = wanted;
  setrlimit(RLIMIT_AS, &limit);
}

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return true;
}

[[noreturn]] void run_child(int fd, const std::function<std::string()>& work, const IsolationLimits& limits) {
  // A crash kills the child plainly, whatever crash handlers the parent installed (a
  // sanitizer's, a fuzzer's): its exit by signal is how the parent learns of it.
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(signal, SIG_DFL);
  limit_memory(limits.memory_bytes);
  Outcome outcome = Outcome::kResult;
  std::string body;
  try {
    body = work();
  } catch (const IoError& e) {
    outcome = Outcome::kIoError, body = e.what();
  } catch (const ParseError& e) {
    outcome = Outcome::kParseError, body = e.what();
  } catch (const InvalidInputError& e) {
    outcome = Outcome::kInvalidInputError, body = e.what();
  } catch (const Error& e) {
    outcome = Outcome::kError, body = e.what();
  } catch (const std::bad_alloc&) {
    outcome = Outcome::kOutOfMemory, body.clear();
  } catch (const std::exception& e) {
    outcome = Outcome::kOtherException, body = e.what();
  } catch (...) {
    outcome = Outcome::kOtherException, body = "an exception of unknown type";
  }
  ByteWriter header;
  header.put(outcome);
  header.put<std::uint64_t>(body.size());
  const bool sent = write_all(fd, header.bytes().data(), header.bytes().size()) && write_all(fd, body.data(), body.size());
  // _exit: the parent's atexit handlers, static destructors and stdio buffers are its own.
  _exit(sent ? 0 : 1);
}

/// Everything the child writes, until it closes the pipe or the deadline passes (false).
bool read_reply(int fd, double seconds, std::string& reply) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  char chunk[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd ready{fd, POLLIN, 0};
    const int polled = ::poll(&ready, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) return false;
    const ssize_t got = ::read(fd, chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return true;  // closed (or broken: the exit status tells)
    reply.append(chunk, static_cast<std::size_t>(got));
  }
}

int wait_for(pid_t child) {
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

}  // namespace

IsolationLimits reader_limits() {
  IsolationLimits limits;
  limits.memory_bytes = static_cast<std::size_t>(positive_number("SKINPOSE_READER_MEMORY_MB", static_cast<double>(limits.memory_bytes >> 20)) * (1 << 20));
  limits.seconds = positive_number("SKINPOSE_READER_SECONDS", limits.seconds);
  return limits;
}

std::string isolated_call(const std::function<std::string()>& work, const IsolationLimits& limits, const std::string& source, const std::string& what) {
  int pipe_ends[2];
  if (::pipe(pipe_ends) != 0) throw IoError(fmt::format("{}: cannot start {} to read it: {}", source, what, std::strerror(errno)));
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(pipe_ends[0]), ::close(pipe_ends[1]);
    throw IoError(fmt::format("{}: cannot start {} to read it: {}", source, what, std::strerror(error)));
  }
  if (child == 0) {
    ::close(pipe_ends[0]);
    run_child(pipe_ends[1], work, limits);
  }
  ::close(pipe_ends[1]);
  std::string reply;
  const bool finished = read_reply(pipe_ends[0], limits.seconds, reply);
  if (!finished) ::kill(child, SIGKILL);
  ::close(pipe_ends[0]);
  const int status = wait_for(child);
  if (!finished) {
    throw ParseError(fmt::format("{}: {} took longer than {:g} s to read it (SKINPOSE_READER_SECONDS raises the limit)", source, what, limits.seconds));
  }
  if (status != -1 && WIFSIGNALED(status)) {
    throw ParseError(fmt::format("{}: {} crashed reading it ({})", source, what, strsignal(WTERMSIG(status))));
  }
  ByteReader reader(reply, source);
  const bool exited = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!exited || reply.size() < sizeof(Outcome) + sizeof(std::uint64_t)) {
    throw ParseError(fmt::format("{}: {} stopped without an answer (exit status {})", source, what, status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  }
  const auto outcome = reader.get<Outcome>();
  std::string body = reader.get_string();
  switch (outcome) {
    case Outcome::kResult: return body;
    case Outcome::kIoError: throw IoError(body);
    case Outcome::kParseError: throw ParseError(body);
    case Outcome::kInvalidInputError: throw InvalidInputError(body);
    case Outcome::kError: throw Error(body);
    case Outcome::kOutOfMemory:
      throw ParseError(fmt::format("{}: {} needed more than {} MB to read it (SKINPOSE_READER_MEMORY_MB raises the limit)", source, what, limits.memory_bytes >> 20));
    case Outcome::kOtherException: throw ParseError(fmt::format("{}: {} failed to read it: {}", source, what, body.substr(0, body.find('\n'))));
  }
  throw ParseError(fmt::format("{}: {} gave an answer of an unknown kind", source, what));
}

}  // namespace skinpose
