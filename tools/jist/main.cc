// jist: pick-and-place motion planning in clutter (the JIST planner) on a MuJoCo testbed.
#include "commands.h"

int main(int argc, char** argv) { return jist::cli::Main(argc, argv); }
