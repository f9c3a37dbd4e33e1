// Placeholder entry point; the command line is being built (issue 2).
#include <cstdio>
int main() {
  std::puts("csm: the command line is not built yet");
  return 3;
}
