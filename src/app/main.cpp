#include "app/cli.hpp"

int main(int argc, char** argv) { return rdem::runCommandLine(argc, argv); }
