#pragma once
// The arrow structure of the coupled Newton matrix (docs/theory.md section 5): the bodies'
// coordinates first, a dense block, then one banded block per line that couples to the
// bodies only through its end connections and never to another line:
//
//     [ B    U_1  U_2 ... ]      B   : nb x nb (all bodies, dense)
//     [ L_1  A_1          ]      A_k : n_k x n_k banded (line k)
//     [ L_2       A_2     ]      L_k : n_k x nb (line rows, body columns)
//     [ ...           ... ]      U_k : nb x n_k (body rows, line columns)
//
// Blocks follow each other without gaps: block k starts at offset_k = nb + sum_{j<k} n_j.

#include <utility>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/solve/band_matrix.hpp"

namespace floatsweep::engine::solve {

struct ArrowBlock {
  int offset = 0;  ///< first coordinate of the block in the whole system
  /// The block's rows where L_k (and the columns where U_k) may be non-zero, ascending: the
  /// line's coordinates at its end connections (every row when its shape names none).
  std::vector<int> coupled;
  BandMatrix band;            ///< A_k
  core::MatX lower_coupling;  ///< L_k: n_k x nb
  core::MatX upper_coupling;  ///< U_k: nb x n_k
};

/// Shape of one block: its size and band half-widths.
struct ArrowBlockShape {
  ArrowBlockShape() = default;
  ArrowBlockShape(int size_, int lower_, int upper_, std::vector<int> coupled_ = {})
      : size(size_), lower(lower_), upper(upper_), coupled(std::move(coupled_)) {}
  int size = 0;
  int lower = 0;
  int upper = 0;
  std::vector<int> coupled;  ///< ArrowBlock::coupled (empty: every row)
};

class ArrowMatrix {
 public:
  ArrowMatrix() = default;
  /// nb body coordinates, then the blocks in order; everything zero.
  ArrowMatrix(int nb, const std::vector<ArrowBlockShape>& blocks);

  int size() const { return size_; }
  int body_size() const { return static_cast<int>(body.rows()); }

  void set_zero();
  /// Zeroes line block k: its band and its couplings with the bodies.
  void set_zero_block(std::size_t k);
  /// Zeroes the bodies' block and every block's couplings with it (not the bands; in the
  /// coupled rows only).
  void set_zero_bodies();
  /// this += c * other (same shape).
  void add_scaled(double c, const ArrowMatrix& other);
  /// this = a x + b y + c z (the same shape), in one pass over the storage: the Newton matrix
  /// from M, C and K.
  void set_combination(double a, const ArrowMatrix& x, double b, const ArrowMatrix& y, double c,
                       const ArrowMatrix& z);
  /// The same for the line blocks marked in `blocks` (one flag per block) only; the bodies'
  /// block and the other lines are left as they are.
  void set_combination_blocks(double a, const ArrowMatrix& x, double b, const ArrowMatrix& y,
                              double c, const ArrowMatrix& z, const std::vector<char>& blocks);
  /// The same for the bodies' block and every block's couplings only (not the bands).
  void set_combination_bodies(double a, const ArrowMatrix& x, double b, const ArrowMatrix& y,
                              double c, const ArrowMatrix& z);
  /// A x.
  core::VecX multiply(const core::VecX& x) const;
  /// The whole matrix, dense (tests, and the dense fallback for small systems).
  core::MatX to_dense() const;
  /// The block holding coordinate i, or -1 for a body coordinate.
  int block_of(int i) const;

  core::MatX body;  ///< B: nb x nb
  std::vector<ArrowBlock> blocks;

 private:
  int size_ = 0;
};

}  // namespace floatsweep::engine::solve
