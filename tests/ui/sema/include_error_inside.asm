// asmc check
units mm deg
include "included/parts.asm"
const pitch = 40 mm
part P = box(pitch, 40, 20)
