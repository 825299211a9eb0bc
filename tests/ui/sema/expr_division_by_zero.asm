// asmc check
units mm deg
const n = 0
part P = box(40 / n, 40, 20)
