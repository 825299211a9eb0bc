// asmc check
units mm deg
include "included/no_such_cell.asm"
part P = box(40, 40, 20)
