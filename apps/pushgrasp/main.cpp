#include <iostream>
#include <string>
#include <vector>

#include "apps/pushgrasp/cli.hpp"

int main(int argc, char** argv) {
  return pushgrasp::apps::RunPushgrasp(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
