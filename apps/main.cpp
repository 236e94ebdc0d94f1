#include "apps/commands.h"

int main(int argc, char** argv) { return seaway::apps::run_cli(argc, argv); }
