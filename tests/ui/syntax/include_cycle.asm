// asmc check
units mm deg
include "included/includes_back.asm"
part P = box(40, 40, 20)
