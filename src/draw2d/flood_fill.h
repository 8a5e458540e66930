// Flood fill from a seed (the lecture notes' boundary/interior fill): a grid of cell values in,
// the 4- or 8-connected region of cells equal to the seed's value, reached from the seed,
// replaced by new_value out. Iterative with an explicit stack of cells (no recursion, so no
// depth limit): each cell is pushed at most once, as it is recoloured, so the work and the stack
// are O(cells). A seed outside the grid or already holding new_value changes nothing.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace candela::draw2d {

enum class Connectivity : uint8_t { Four, Eight };

struct Grid32 {
  int width = 0, height = 0;
  std::vector<uint32_t> cells;  // width * height, row-major
  uint32_t& at(int x, int y) { return cells[size_t(y) * width + x]; }
  uint32_t at(int x, int y) const { return cells[size_t(y) * width + x]; }
};

// Returns the number of cells recoloured.
size_t flood_fill(Grid32& grid, int seed_x, int seed_y, uint32_t new_value,
                  Connectivity connectivity);

}  // namespace candela::draw2d
