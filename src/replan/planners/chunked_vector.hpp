#pragma once
// An append-only array in fixed-size chunks: growing it allocates one new chunk and never
// moves or copies what is stored (a std::vector of millions of edges copies them all when it
// grows: a stall of tens to hundreds of milliseconds in the middle of a planning budget).
// Element i lives in chunk i >> Bits at i & (2^Bits - 1). clear() keeps the chunks for reuse.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace replan {

template <class T, int Bits = 14>
class ChunkedVector {
 public:
  static constexpr std::size_t kChunk = std::size_t{1} << Bits;

  ChunkedVector() = default;
  ChunkedVector(const ChunkedVector& o) : size_(o.size_) {
    for (std::size_t c = 0; c * kChunk < o.size_; ++c) {
      chunks_.push_back(std::make_unique_for_overwrite<T[]>(kChunk));
      for (std::size_t i = 0; i < kChunk && c * kChunk + i < o.size_; ++i) chunks_[c][i] = o.chunks_[c][i];
    }
  }
  ChunkedVector& operator=(const ChunkedVector& o) {
    if (this != &o) {
      ChunkedVector copy(o);
      std::swap(chunks_, copy.chunks_);
      std::swap(size_, copy.size_);
    }
    return *this;
  }
  ChunkedVector(ChunkedVector&&) noexcept = default;
  ChunkedVector& operator=(ChunkedVector&&) noexcept = default;

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }

  T& operator[](std::size_t i) { return chunks_[i >> Bits][i & (kChunk - 1)]; }
  const T& operator[](std::size_t i) const { return chunks_[i >> Bits][i & (kChunk - 1)]; }

  void push_back(const T& value) {
    if ((size_ >> Bits) == chunks_.size()) chunks_.push_back(std::make_unique_for_overwrite<T[]>(kChunk));
    (*this)[size_++] = value;
  }

 private:
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace replan
