// Built only with FUZZC_SANITIZE: proves the sanitizers are really on, so a
// green sanitized run means something. `heap` reads past an allocation,
// `overflow` overflows a signed int; each must be stopped with its report.

#include <climits>
#include <cstring>
#include <memory>

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "heap") == 0) {
    const auto values = std::make_unique<int[]>(4);
    return values[argc + 3];  // argc == 2: index 5 of 4
  }
  if (argc > 1 && std::strcmp(argv[1], "overflow") == 0) {
    int big = INT_MAX - 1;
    big += argc;  // argc == 2: INT_MAX + 1
    return big;
  }
  return 0;
}
