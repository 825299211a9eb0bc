// asmc check
units mm deg
const pitch = 40 mm
part P = box(2 * pich, 40, 20)
