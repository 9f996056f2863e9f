#include "app/interrupt_handler.hpp"

#include <atomic>
#include <csignal>
#include <initializer_list>
#include <unistd.h>

namespace bijam::app {

namespace {

// What an interrupted batch reports; plain atomics because a signal handler may touch nothing
// else.
std::atomic<std::size_t> tasks_done{0}, tasks_total{0};
std::atomic<const char*> counted_noun{"packings"};

// Decimal digits of n into buf (no allocation, async-signal-safe); returns the length.
std::size_t digits(std::size_t n, char* buf) {
  char tmp[24];
  std::size_t k = 0;
  do {
    tmp[k++] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n > 0);
  for (std::size_t i = 0; i < k; ++i)
    buf[i] = tmp[k - 1 - i];
  return k;
}

extern "C" void on_counted_signal(int sig) {
  char msg[200];
  std::size_t len = 0;
  auto put = [&](const char* s) {
    while (*s && len < sizeof msg - 1)
      msg[len++] = *s++;
  };
  put(sig == SIGINT ? "bijam: interrupted (SIGINT): " : "bijam: terminated (SIGTERM): ");
  len += digits(tasks_done.load(), msg + len);
  put(" of ");
  len += digits(tasks_total.load(), msg + len);
  put(" ");
  put(counted_noun.load());
  put(" done; rerun with --resume to run the rest\n");
  const ssize_t ignored = ::write(STDERR_FILENO, msg, len);
  (void)ignored;
  ::_exit(128 + sig);
}

} // namespace

void on_interrupt(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    sigaction(sig, nullptr, &old);
    if (old.sa_handler != SIG_IGN)
      sigaction(sig, &sa, nullptr);
  }
}

void report_counts_on_interrupt(const char* counted) {
  counted_noun = counted;
  on_interrupt(on_counted_signal);
}

void count_for_interrupt(std::size_t done, std::size_t total) {
  tasks_done = done;
  tasks_total = total;
}

} // namespace bijam::app
