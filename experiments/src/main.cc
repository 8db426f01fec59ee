// objik: the command line of the ObjIK testbed (CONTRACT.md).
#include <iostream>

#include "objik/exp/cli.h"

int main(int argc, char** argv) {
  return objik::exp::RunCli(argc, argv, std::cout, std::cerr);
}
