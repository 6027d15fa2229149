// The finite rotation groups (the symmetries of the regular solids, the
// cyclic and dihedral groups) in SciPy's order, and the reduction of a
// rotation by such groups: the l p r of least angle.
#pragma once

#include <cstddef>

#include "core/batch.hpp"
#include "core/types.hpp"

namespace rotcalc {

// kind: 'I' (icosahedral, 60 elements), 'O' (octahedral, 24), 'T'
// (tetrahedral, 12), 'C' (cyclic C_n: n turns by 360 k / n degrees about the
// main axis) or 'D' (dihedral D_n: C_n, then n half turns about the axes at
// 180 k / n degrees from the next coordinate axis in the plane orthogonal
// to the main axis); order: n for C and D. axis: 0, 1, 2 = x, y, z.
// 0 for an unknown kind or n < 1.
std::size_t group_size(char kind, std::size_t order);

// Elements first .. first + count - 1 as canonical quaternions (4 doubles
// each), in the order of SciPy's create_group. The turns of C and D are
// computed in degrees (angle.hpp), so a quarter or half turn is exact.
// Status::bad_argument if the range leaves the group.
BatchResult group_elements(char kind, std::size_t order, int axis, std::size_t first,
                           std::size_t count, double* q);

// For each of the m quaternions p: the l (of nl) and r (of nr) for which
// l p r has the largest |w|, that is the least angle 2 acos |w|, the first
// such pair in the order l * nr + r (SciPy's argmax); reduced gets l p r
// (canonical), left and right the indices as doubles.
void reduce(const double* p, std::size_t m, const double* left, std::size_t nl,
            const double* right, std::size_t nr, double* reduced, double* left_index,
            double* right_index);

}  // namespace rotcalc
