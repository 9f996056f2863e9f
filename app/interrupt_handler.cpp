#include "app/interrupt_handler.hpp"

#include <csignal>
#include <initializer_list>

namespace bijam::app {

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

} // namespace bijam::app
