// The allocator of the packing's large arrays: small blocks and large ones (2 MiB and
// more, aligned to 2 MiB) hold their contents through a vector's growth and release.

#include <QtTest>

#include <cstdint>
#include <vector>

#include "common/huge_page_allocator.hpp"

using namespace soilfabric;

class TestHugePageAllocator : public QObject {
  Q_OBJECT

 private slots:
  void largeBlocksAreAlignedToHugePages() {
    HugePageAllocator<double> allocator;
    const std::size_t n = HugePageAllocator<double>::kHugePageBytes / sizeof(double) + 3;
    double* block = allocator.allocate(n);
    QCOMPARE(reinterpret_cast<std::uintptr_t>(block) % HugePageAllocator<double>::kHugePageBytes,
             std::uintptr_t{0});
    block[0] = 1.0;
    block[n - 1] = 2.0;  // the whole block is usable
    QCOMPARE(block[0] + block[n - 1], 3.0);
    allocator.deallocate(block, n);
  }

  // Growth copies from small blocks into large ones, and between large ones.
  void vectorKeepsItsContentsThroughGrowth() {
    std::vector<std::int64_t, HugePageAllocator<std::int64_t>> v;
    for (std::int64_t i = 0; i < 1'000'000; ++i) v.push_back(3 * i + 1);  // 8 MB
    bool intact = true;
    for (std::int64_t i = 0; i < 1'000'000; ++i)
      intact = intact && v[static_cast<std::size_t>(i)] == 3 * i + 1;
    QVERIFY(intact);
    v.resize(10);
    v.shrink_to_fit();  // back into a small block
    QCOMPARE(v.size(), std::size_t{10});
    QCOMPARE(v[9], std::int64_t{28});
  }

  void impossibleSizeThrows() {
    HugePageAllocator<double> allocator;
    QVERIFY_THROWS_EXCEPTION(std::bad_array_new_length,
                             allocator.allocate(static_cast<std::size_t>(-1) / sizeof(double)));
  }
};

QTEST_APPLESS_MAIN(TestHugePageAllocator)
#include "test_huge_page_allocator.moc"
