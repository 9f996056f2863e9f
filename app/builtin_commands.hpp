#pragma once

#include "app/analyse_command.hpp"
#include "app/command.hpp"
#include "app/compare_command.hpp"
#include "app/converge_command.hpp"
#include "app/diagram_command.hpp"
#include "app/equivalence_command.hpp"
#include "app/export_command.hpp"
#include "app/reanalyse_command.hpp"
#include "app/render_command.hpp"
#include "app/run_command.hpp"
#include "app/scaling_command.hpp"
#include "app/sweep_commands.hpp"

namespace bijam::app {

// Every command `bijam` has, one line each, in the order `bijam --help` and the messages that
// name the commands list them. main.cpp runs this list; a test runs it with one of its own
// added (tests/test_command_registry.cpp).
inline constexpr CommandFactory builtin_commands[] = {
    &make_command<RunCommand>,       &make_command<SweepCommand>,
    &make_command<MergeCommand>,     &make_command<TableCommand>,
    &make_command<DiagramCommand>,   &make_command<ExportCommand>,
    &make_command<RenderCommand>,    &make_command<ConvergeCommand>,
    &make_command<ScalingCommand>,   &make_command<CompareCommand>,
    &make_command<ReanalyseCommand>, &make_command<EquivalenceCommand>,
    &make_command<AnalyseCommand>,
};

} // namespace bijam::app
