#pragma once
// Moving the particles' numbers between their arrays (one number of every particle each) and
// records (every number of one particle), eight particles at a time: the pair loop's force pass
// reads 14 numbers of each of a pair's particles, and from records it takes two cache lines a
// particle where from the arrays it took 14, each load with its own address. With AVX-512 the
// eight are moved as an 8 x 8 transpose in registers; elsewhere number by number. Data movement
// only: the results are the same bits either way.

#include <cstddef>
#include <cstdint>

#if defined(__AVX512F__)
// GCC 12 warns of the placeholder its own AVX-512 shuffles leave undefined (its bug 105593).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
#endif

namespace ptdoe::dem::detail {

// A particle's record: 16 numbers, two cache lines (a 64-byte-aligned array of them).
inline constexpr int kRecordNumbers = 16;
// The numbers of Engine's kinematics records (what the force pass reads of a particle).
enum KinematicsNumber : int { kUx, kUy, kUz, kOx, kOy, kOz, kVx, kVy, kVz, kWx, kWy, kWz, kInverseMass, kInverseInertia };

#if defined(__AVX512F__)
// Rows r[0..7] become columns: afterwards r[k] holds element k of each row in row order.
inline void transpose_8x8(__m512d (&r)[8]) {
  __m512d t[8], u[8];
  for (int k = 0; k < 8; k += 2) {  // pairs of rows interleaved within each 128-bit lane
    t[k] = _mm512_unpacklo_pd(r[k], r[k + 1]);
    t[k + 1] = _mm512_unpackhi_pd(r[k], r[k + 1]);
  }
  for (int k = 0; k < 8; k += 4) {  // 128-bit lanes gathered from two such pairs
    u[k] = _mm512_shuffle_f64x2(t[k], t[k + 2], 0x88);
    u[k + 1] = _mm512_shuffle_f64x2(t[k + 1], t[k + 3], 0x88);
    u[k + 2] = _mm512_shuffle_f64x2(t[k], t[k + 2], 0xdd);
    u[k + 3] = _mm512_shuffle_f64x2(t[k + 1], t[k + 3], 0xdd);
  }
  for (int k = 0; k < 4; ++k) {  // and from the two halves
    r[k] = _mm512_shuffle_f64x2(u[k], u[k + 4], 0x88);
    r[k + 4] = _mm512_shuffle_f64x2(u[k], u[k + 4], 0xdd);
  }
}
#endif

// Writes records[i] = {field[0][i], ..., field[15][i]} for i in [begin, end); `field` holds 16
// array pointers (a null one writes zeros).
inline void arrays_to_records(const double* const (&field)[kRecordNumbers], double* records, long begin, long end) {
  long i = begin;
#if defined(__AVX512F__)
  for (; i + 8 <= end; i += 8) {
    for (int half = 0; half < 2; ++half) {
      __m512d r[8];
      for (int f = 0; f < 8; ++f) {
        const double* a = field[8 * half + f];
        r[f] = a ? _mm512_loadu_pd(a + i) : _mm512_setzero_pd();
      }
      transpose_8x8(r);
      for (int p = 0; p < 8; ++p) _mm512_store_pd(records + (i + p) * kRecordNumbers + 8 * half, r[p]);
    }
  }
#endif
  for (; i < end; ++i) {
    for (int f = 0; f < kRecordNumbers; ++f) records[i * kRecordNumbers + f] = field[f] ? field[f][i] : 0.0;
  }
}

// Writes out[f][q] = records[index[q]][f] for q in [0, count) and every f, where `out` holds 16
// 64-byte-aligned rows of kCapacity numbers, a multiple of 8 (the last eight are written whole,
// the lanes beyond count from index[0]).
template <int kCapacity>
void records_to_rows(const double* records, const std::uint32_t* index, int count, double (*out)[kCapacity]) {
  static_assert(kCapacity % 8 == 0);
  int q = 0;
#if defined(__AVX512F__)
  for (; q < count; q += 8) {
    std::uint32_t lane[8];
    for (int p = 0; p < 8; ++p) lane[p] = index[q + p < count ? q + p : 0];
    for (int half = 0; half < 2; ++half) {
      __m512d r[8];
      for (int p = 0; p < 8; ++p) r[p] = _mm512_load_pd(records + static_cast<std::size_t>(lane[p]) * kRecordNumbers + 8 * half);
      transpose_8x8(r);
      for (int f = 0; f < 8; ++f) _mm512_store_pd(out[8 * half + f] + q, r[f]);
    }
  }
#endif
  for (; q < count; ++q) {
    const double* record = records + static_cast<std::size_t>(index[q]) * kRecordNumbers;
    for (int f = 0; f < kRecordNumbers; ++f) out[f][q] = record[f];
  }
}

}  // namespace ptdoe::dem::detail

#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
