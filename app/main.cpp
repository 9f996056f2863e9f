#include "app/builtin_commands.hpp"
#include "app/command_line.hpp"
#include "packing/provenance.hpp"

int main(int argc, char** argv) {
  bijam::record_command_line(argc, argv);
  return bijam::app::run_command_line(argc, argv, bijam::app::builtin_commands);
}
