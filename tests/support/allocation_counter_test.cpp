#include "tests/support/allocation_counter.hpp"

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <malloc.h>
#include <new>
#include <thread>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace uvms::testing {
namespace {

// Storing the pointer through a volatile keeps the compiler from eliding an
// allocation whose result is otherwise unused (GCC removes malloc/free and
// new/delete pairs).
void* volatile g_sink = nullptr;
void escape(void* p) {
  g_sink = p;
}
template <class T>
T* kept(T* p) {
  escape(p);
  return p;
}

TEST(AllocationCounter, StaysAtZeroWithoutAllocations) {
  const AllocationCounter counter;
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    sum += 0.5 * i;
  }
  EXPECT_DOUBLE_EQ(sum, 2475.0);
  EXPECT_EQ(counter.count(), 0U);
}

// Counts the calls made by `allocate`, which frees what it allocates.
template <class Allocate>
std::size_t callsOf(Allocate allocate) {
  const AllocationCounter counter;
  allocate();
  return counter.count();
}

TEST(AllocationCounter, CountsEachCAllocatorFunction) {
  EXPECT_EQ(callsOf([] { std::free(kept(std::malloc(24))); }), 1U) << "malloc";
  EXPECT_EQ(callsOf([] { std::free(kept(std::calloc(3, 8))); }), 1U) << "calloc";
  EXPECT_EQ(callsOf([] { std::free(kept(std::aligned_alloc(64, 128))); }), 1U) << "aligned_alloc";
  EXPECT_EQ(callsOf([] { std::free(kept(memalign(32, 40))); }), 1U) << "memalign";
  EXPECT_EQ(callsOf([] { std::free(kept(valloc(100))); }), 1U) << "valloc";
  EXPECT_EQ(callsOf([] { std::free(kept(pvalloc(100))); }), 1U) << "pvalloc";
  EXPECT_EQ(callsOf([] {
              void* p = nullptr;
              if (posix_memalign(&p, 64, 100) == 0) {
                std::free(kept(p));
              }
            }),
            1U)
      << "posix_memalign";
  void* p = kept(std::malloc(8));
  EXPECT_EQ(callsOf([&p] { p = kept(std::realloc(p, 4096)); }), 1U) << "realloc";
  EXPECT_EQ(callsOf([&p] { p = kept(reallocarray(p, 1024, 8)); }), 1U) << "reallocarray";
  std::free(p);
}

struct alignas(64) CacheLine {
  double values[8];
};

TEST(AllocationCounter, CountsEveryOperatorNewForm) {
  const AllocationCounter counter;
  int* one = kept(new int(1));
  int* many = kept(new int[4]);
  int* maybe = kept(new (std::nothrow) int(2));
  int* maybe_many = kept(new (std::nothrow) int[4]);
  CacheLine* line = kept(new CacheLine());
  CacheLine* lines = kept(new CacheLine[2]);
  CacheLine* maybe_line = kept(new (std::nothrow) CacheLine());
  CacheLine* maybe_lines = kept(new (std::nothrow) CacheLine[2]);
  EXPECT_EQ(counter.count(), 8U);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(line) % 64, 0U);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(maybe_lines) % 64, 0U);
  delete one;
  delete[] many;
  delete maybe;
  delete[] maybe_many;
  delete line;
  delete[] lines;
  delete maybe_line;
  delete[] maybe_lines;
  EXPECT_EQ(counter.count(), 8U) << "delete is not an allocation";
}

// The reason the counter interposes the C allocator: Eigen's heap goes
// through std::malloc, not operator new.
TEST(AllocationCounter, SeesEigenDynamicSizeAllocations) {
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(64, 64);
  const Eigen::VectorXd v = Eigen::VectorXd::Ones(64);
  Eigen::VectorXd w(64);
  {
    const AllocationCounter counter;
    const Eigen::VectorXd copy = v;
    EXPECT_EQ(counter.count(), 1U) << "a dynamic-size vector's storage";
    EXPECT_DOUBLE_EQ(copy.sum(), 64.0);
  }
  {
    const AllocationCounter counter;
    w = m * v;  // aliasing-safe product: evaluates into a temporary
    EXPECT_GE(counter.count(), 1U);
  }
  {
    const AllocationCounter counter;
    w.noalias() = m * v;
    EXPECT_EQ(counter.count(), 0U);
  }
  EXPECT_DOUBLE_EQ(w.sum(), 64.0);
}

TEST(AllocationCounter, SeesVectorGrowthButNotPushesWithinCapacity) {
  std::vector<double> values;
  values.reserve(4);
  {
    const AllocationCounter counter;
    for (int i = 0; i < 4; ++i) {
      values.push_back(i);
    }
    EXPECT_EQ(counter.count(), 0U);
  }
  const AllocationCounter counter;
  values.push_back(4.0);
  EXPECT_EQ(counter.count(), 1U);
  EXPECT_EQ(values.size(), 5U);
}

TEST(AllocationCounter, CountsOnlyTheCurrentThread) {
  std::atomic<bool> go{false};
  std::size_t worker_count = 0;
  std::thread worker([&] {
    while (!go.load()) {
    }
    const AllocationCounter counter;
    void* p = std::malloc(16);
    escape(p);
    std::free(p);
    std::vector<int> grown(32, 1);
    worker_count = counter.count();
  });
  const AllocationCounter counter;
  go.store(true);
  worker.join();
  EXPECT_EQ(worker_count, 2U);
  EXPECT_EQ(counter.count(), 0U);
}

}  // namespace
}  // namespace uvms::testing
