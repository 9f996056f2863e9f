#pragma once

namespace bijam::app {

// Installs `handler` for SIGINT and SIGTERM, except where the signal was ignored at
// start (nohup, a background job of a script): that choice of the caller stays.
void on_interrupt(void (*handler)(int));

} // namespace bijam::app
