// step() allocates nothing: the workspace is sized once, at construction. The global operator
// new of this test program counts allocations (only this file replaces it).

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "openpost/integrators/rk4.hpp"
#include "openpost/integrators/shanks8.hpp"
#include "test_systems.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace openpost::integrators {
namespace {

template <typename Stepper>
long allocations_in_steps() {
  Stepper stepper(6);
  test::TwoBody f{1.0};
  std::array<double, 6> x = test::periapsis_state(1.0, 1.0, 0.5, 0.3);
  std::array<double, 6> out{};
  const long before = g_allocations.load();
  bool ok = test::integrate(stepper, f, 0.0, x, 0.01, 100);
  stepper.reset();
  ok = ok && stepper.step(f, 1.0, x, 0.01).ok();
  if (const auto dense = stepper.dense_output()) dense->state_at(1.005, out);
  const long after = g_allocations.load();
  EXPECT_TRUE(ok);
  return after - before;
}

TEST(Allocation, StepsAndDenseOutputAllocateNothing) {
  EXPECT_EQ(allocations_in_steps<Rk4>(), 0);
  EXPECT_EQ(allocations_in_steps<Shanks8>(), 0);
}

TEST(Allocation, TheCounterCounts) {
  const long before = g_allocations.load();
  const Rk4 stepper(6);  // the workspace
  EXPECT_EQ(g_allocations.load() - before, 1);
  EXPECT_EQ(stepper.dimension(), 6u);
}

}  // namespace
}  // namespace openpost::integrators
