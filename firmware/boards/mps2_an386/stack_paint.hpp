// Stack usage measurement by painting: the reserve is filled with a pattern at startup, and the deepest overwritten
// word tells how much of it was ever used (board::stack_high_water_bytes).
#pragma once

namespace vertebra::board {

// Fills the unused part of the main stack reserve with the paint pattern. Called once by the startup code.
void paint_stack();

}  // namespace vertebra::board
