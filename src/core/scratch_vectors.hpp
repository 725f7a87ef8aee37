// The scratch vectors of the step, sized anew at each use: grown geometrically, so that
// once they have met their largest size the step allocates nothing.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace undex {

/// Room for n elements in `v`; when it must grow, to at least twice its capacity.
/// std::vector::assign (and a resize after a shrink) allocates only the size asked for, so
/// a size that creeps up (the cells of a grid that widens, the particles of the active
/// rungs) would reallocate at every new largest size; this way it does so a few times in a
/// run, all early.
template <class T>
void reserveGrowing(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(std::max(n, 2 * v.capacity()));
}

/// v.assign(n, value), growing as reserveGrowing does.
template <class T>
void assignGrowing(std::vector<T>& v, std::size_t n, const T& value) {
  reserveGrowing(v, n);
  v.assign(n, value);
}

/// v.resize(n), growing as reserveGrowing does.
template <class T>
void resizeGrowing(std::vector<T>& v, std::size_t n) {
  reserveGrowing(v, n);
  v.resize(n);
}

}  // namespace undex
