// pendular-solve: see app/cli.cpp (the command line lives there so tests can call it).
#include "app/cli.hpp"

int main(int argc, char** argv) {
  return pendular::app::solve_main(argc, argv);
}
