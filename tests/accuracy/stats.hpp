// Worst and median of a stream of errors without storing them: the worst is
// exact; the median is the mean of the histogram bin (2^(1/128) wide, 0.5%
// relative) that holds it, so it is exact when the values in that bin are
// equal (typical: errors of 0.5 or 1 ulp) and within 0.5% otherwise.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace accuracy {

class Stat {
 public:
  void add(double x) {
    ++count_;
    if (std::isnan(x)) {
      ++nan_;
      return;
    }
    if (x > worst_) worst_ = x;
    if (x <= 0.0) {
      ++zero_;
      return;
    }
    if (bins_.empty()) {
      bins_.assign(kBins, 0);
      sums_.assign(kBins, 0.0);
    }
    int b = static_cast<int>(std::floor((std::log2(x) - kLow) * kPerOctave));
    if (b < 0) b = 0;
    if (b >= kBins) b = kBins - 1;
    ++bins_[b];
    sums_[b] += x;
  }
  void merge(const Stat& o) {
    count_ += o.count_;
    nan_ += o.nan_;
    zero_ += o.zero_;
    if (o.worst_ > worst_) worst_ = o.worst_;
    if (!o.bins_.empty()) {
      if (bins_.empty()) {
        bins_.assign(kBins, 0);
        sums_.assign(kBins, 0.0);
      }
      for (int i = 0; i < kBins; ++i) {
        bins_[i] += o.bins_[i];
        sums_[i] += o.sums_[i];
      }
    }
  }
  std::uint64_t count() const { return count_; }
  std::uint64_t nans() const { return nan_; }
  double worst() const { return nan_ ? NAN : worst_; }
  double worst_finite() const { return worst_; }
  // Median of the non-NaN values (the mean of its bin).
  double median() const {
    const std::uint64_t n = count_ - nan_;
    if (n == 0) return NAN;
    const std::uint64_t half = (n + 1) / 2;
    if (zero_ >= half) return 0.0;
    std::uint64_t seen = zero_;
    for (int i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen >= half) return sums_[i] / bins_[i];
    }
    return worst_;
  }

 private:
  static constexpr int kPerOctave = 128;
  static constexpr double kLow = -64.0;  // 2^-64 .. 2^64, clamped at both ends
  static constexpr int kBins = 128 * kPerOctave;
  std::uint64_t count_ = 0, nan_ = 0, zero_ = 0;
  double worst_ = 0.0;
  std::vector<std::uint32_t> bins_;
  std::vector<double> sums_;
};

}  // namespace accuracy
