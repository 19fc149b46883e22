// placeholder until the model API lands (see /tmp/frate_main.cpp)
#include <cstdio>
int main() { std::puts("frate " FRATE_VERSION); return 0; }
