// asmc check
units mm deg
const pitch = 40 mm
const pitch = 45 mm
part P = box(pitch, 40, 20)
