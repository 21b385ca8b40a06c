// LightLab's entry point: everything is in the commands (app/cli.hpp).
#include "app/cli.hpp"

int main(int argc, char** argv) { return lightlab::run_cli(argc, argv); }
