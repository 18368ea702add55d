// What fresh memory costs on this machine, the way a registration takes it: maps MB megabytes,
// faults them in (MADV_POPULATE_WRITE, as register's reserve does) in transparent huge pages or
// in 4 kB pages, then reads one byte per 4 kB page twice (the first read is where a 4 kB
// mapping pays on a paravirtualised guest). Prints milliseconds per step and per MB.
//
//   build/bench/page_cost MB [huge|4k]        e.g. page_cost 110 huge
//
// On this project's VMs the figure depends on what ran before: huge pages freed by another
// process less than ~2 s earlier are cheap, pages the host has taken back (free page
// reporting) are not (docs/benchmarks.md, "Memory is wall time").
#include <sys/mman.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23  // Linux 5.14; older headers lack the name
#endif

namespace {

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || std::atoi(argv[1]) <= 0 ||
      (argc == 3 && std::strcmp(argv[2], "huge") != 0 && std::strcmp(argv[2], "4k") != 0)) {
    std::fprintf(stderr, "usage: page_cost MB [huge|4k]\n");
    return 2;
  }
  const size_t mb = static_cast<size_t>(std::atoi(argv[1]));
  const bool huge = argc < 3 || std::strcmp(argv[2], "huge") == 0;
  const size_t bytes = mb << 20, align = size_t{2} << 20;
  void* raw =
      mmap(nullptr, bytes + align, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) {
    std::perror("page_cost: mmap");
    return 1;
  }
  char* p = reinterpret_cast<char*>((reinterpret_cast<uintptr_t>(raw) + align - 1) & ~(align - 1));
  madvise(p, bytes, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
  auto t = std::chrono::steady_clock::now();
  if (madvise(p, bytes, MADV_POPULATE_WRITE) != 0) {
    std::perror("page_cost: MADV_POPULATE_WRITE");
    return 1;
  }
  const double populate = Ms(t);
  volatile char sink = 0;
  t = std::chrono::steady_clock::now();
  for (size_t i = 0; i < bytes; i += 4096) sink = sink + p[i];
  const double first = Ms(t);
  t = std::chrono::steady_clock::now();
  for (size_t i = 0; i < bytes; i += 4096) sink = sink + p[i];
  const double second = Ms(t);
  std::printf(
      "%zu MB, %s pages: populate %.1f ms, first read %.1f ms, second read %.1f ms; "
      "%.2f ms per MB in all\n",
      mb, huge ? "huge" : "4 kB", populate, first, second,
      (populate + first) / static_cast<double>(mb));
  return 0;
}
