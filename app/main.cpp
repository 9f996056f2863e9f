#include <cstdio>

int main() {
  std::puts("bijam: under construction");
  return 0;
}
