// asmc check
units mm deg
include "included/in_metres.asm"
part P = box(40, 40, 20)
