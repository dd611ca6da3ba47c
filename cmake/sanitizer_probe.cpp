// SPDX-License-Identifier: BSD-3-Clause
// Deliberate defects for the self-check of a GLIDETRACK_SANITIZE build (CMakeLists.txt): run
// with the name of one, the sanitizer meant to catch it must report it and end the process; run
// with "none", it must exit 0. The checks show that the instrumentation is really on.
#include <climits>
#include <cstring>

int main(int argc, char** argv) {
  const char* what = argc > 1 ? argv[1] : "none";
  volatile double huge = 1e300;
  volatile int big = INT_MAX;
  if (std::strcmp(what, "float-cast-overflow") == 0) {
    volatile int r = static_cast<int>(huge);
    return r == 0 && r != 0;
  }
  if (std::strcmp(what, "signed-overflow") == 0) {
    volatile int r = big + 1;
    return r == 0 && r != 0;
  }
  if (std::strcmp(what, "heap-buffer-overflow") == 0) {
    int* p = new int[4];
    volatile int v = p[static_cast<int>(huge > 0.0) * 4];
    delete[] p;
    return v == 0 && v != 0;
  }
  if (std::strcmp(what, "leak") == 0) {
    int* volatile p = new int[100];
    p = nullptr;
    return p == nullptr ? 0 : 1;
  }
  return 0;
}
