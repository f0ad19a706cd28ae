#pragma once
// The pendular-solve command line as a function, so that tests (tests/fuzz/) can drive
// exactly what the executable does in a forked process without paying its start-up.
namespace pendular::app {

/// Parses argv and runs the subcommand; returns the process exit status (0 ok, 1 the run
/// failed, 2 invalid input or command line).
int solve_main(int argc, char** argv);

} // namespace pendular::app
