// The benchmark's native contestant: the same core kernels RotationArray
// runs in WASM, compiled with g++ -O3 -march=native (build/bench, CMake
// option ROTCALC_BENCH), on the same inputs (raw doubles written by
// bench/bench.mjs) and the same pipeline per task: a fresh array for the
// intermediate canonical quaternions (as RotationArray allocates its
// storage), then the export kernel into a preallocated output. No copies
// through a scratch buffer: that is the WASM boundary's cost, measured by
// the comparison.
//
//   rotcalc_bench_native <input dir> <N> <repetitions> [task]
// prints one line per task (or for the one named): "<task> <median ns per
// rotation> <checksum>". bench.mjs runs one task at a time, just before the
// JS contestants of that task, so that all of them meet the same machine load.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <string>
#include <vector>

#include "core/batch.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using rotcalc::EulerSequence;
using rotcalc::Status;

std::vector<double> read(const std::string& path, std::size_t count) {
  std::vector<double> v(count);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f || std::fread(v.data(), sizeof(double), count, f) != count) {
    std::fprintf(stderr, "native bench: cannot read %zu doubles from %s\n", count, path.c_str());
    std::exit(2);
  }
  std::fclose(f);
  return v;
}

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "native bench: %s failed\n", what);
    std::exit(3);
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: %s <input dir> <N> <repetitions> [task]\n", argv[0]);
    return 2;
  }
  // Keep freed blocks for reuse, as a long-running program's allocator
  // does: by default glibc maps each block above its threshold (at most 32
  // MiB) afresh and unmaps it on free, so every run paid page faults on
  // zero pages; slerp's three 32 MB arrays measured 230 instead of 67 ns
  // per rotation. (A fresh 32 MB Float64Array measured about 0.8 ns per
  // rotation in V8 here.)
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  const std::string only = argc == 5 ? argv[4] : "";
  const std::string dir = argv[1];
  const std::size_t n = std::strtoull(argv[2], nullptr, 10);
  const int reps = std::atoi(argv[3]);
  const std::vector<double> qa = read(dir + "/q.f64", 4 * n), qb = read(dir + "/q2.f64", 4 * n),
                            m = read(dir + "/m.f64", 9 * n), e = read(dir + "/e.f64", 3 * n),
                            v = read(dir + "/v.f64", 3 * n);
  std::vector<double> out(9 * n);
  EulerSequence zyx;  // intrinsic Z, Y, X
  zyx.axes[0] = 2, zyx.axes[1] = 1, zyx.axes[2] = 0, zyx.intrinsic = true;
  const double t = 0.3;

  struct Task {
    const char* name;
    std::size_t out_width;
    std::function<void()> run;
  };
  double* o = out.data();
  const std::vector<Task> tasks = {
      {"q2m", 9,
       [&] {
         std::vector<double> q(4 * n);
         require(rotcalc::from_quaternions(qa.data(), n, true, q.data()).status == Status::ok, "q2m");
         rotcalc::to_matrices(q.data(), n, o);
       }},
      {"m2q", 4,
       [&] {
         std::vector<double> q(4 * n);
         require(rotcalc::from_matrices(m.data(), n, 1e-6, false, q.data(), nullptr).status == Status::ok, "m2q");
         rotcalc::to_quaternions(q.data(), n, true, o);
       }},
      {"m2euler", 3,
       [&] {
         std::vector<double> q(4 * n);
         require(rotcalc::from_matrices(m.data(), n, 1e-6, false, q.data(), nullptr).status == Status::ok, "m2euler");
         rotcalc::to_euler(zyx, q.data(), n, 1.0, o, nullptr);
       }},
      {"exp", 9,
       [&] {
         std::vector<double> q(4 * n);
         require(rotcalc::from_rotation_vectors(e.data(), n, 1.0, q.data()).status == Status::ok, "exp");
         rotcalc::to_matrices(q.data(), n, o);
       }},
      {"log", 3,
       [&] {
         std::vector<double> q(4 * n);
         require(rotcalc::from_matrices(m.data(), n, 1e-6, false, q.data(), nullptr).status == Status::ok, "log");
         rotcalc::to_rotation_vectors(q.data(), n, 1.0, o);
       }},
      {"apply1", 3,
       [&] {
         double q[4];
         require(rotcalc::from_quaternions(qa.data(), 1, true, q).status == Status::ok, "apply1");
         require(rotcalc::apply_checked(q, 0, v.data(), 3, n, o).status == Status::ok, "apply1");
       }},
      {"applyN", 3,
       [&] {
         std::vector<double> q(4 * n);
         require(rotcalc::from_quaternions(qa.data(), n, true, q.data()).status == Status::ok, "applyN");
         require(rotcalc::apply_checked(q.data(), 4, v.data(), 3, n, o).status == Status::ok, "applyN");
       }},
      {"slerp", 4,
       [&] {
         std::vector<double> a(4 * n), b(4 * n), q(4 * n);
         require(rotcalc::from_quaternions(qa.data(), n, true, a.data()).status == Status::ok, "slerp");
         require(rotcalc::from_quaternions(qb.data(), n, true, b.data()).status == Status::ok, "slerp");
         require(rotcalc::slerp(a.data(), 4, b.data(), 4, &t, 0, n, q.data()).status == Status::ok,
                 "slerp");
         rotcalc::to_quaternions(q.data(), n, true, o);
       }},
  };

  for (const Task& task : tasks) {
    if (!only.empty() && only != task.name) continue;
    for (int w = 0; w < 2; ++w) task.run();  // warm-up: page in, caches, branch predictors
    std::vector<double> ns;
    for (int r = 0; r < reps; ++r) {
      const auto t0 = Clock::now();
      task.run();
      const auto t1 = Clock::now();
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n));
    }
    double checksum = 0.0;  // keeps the work observable; compared with WASM's by bench.mjs
    for (std::size_t k = 0; k < task.out_width * n; ++k) checksum += out[k];
    std::printf("%s %.4f %.17g\n", task.name, median(ns), checksum);
  }
  return 0;
}
