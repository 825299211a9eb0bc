// Included by include_cycle.asm, which it includes again.
include "../include_cycle.asm"
part Q = box(40, 40, 20)
