// asmc check
units mm deg
include "included/missing_size.asm"
part P = box(40, 40, 20)
