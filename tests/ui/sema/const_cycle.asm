// asmc check
units mm deg
const a = b + 1 mm
const b = 2 * a
part P = box(a, 40, 20)
