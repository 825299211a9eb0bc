// asmc check
units mm deg
const mm = 3
const sqrt = 2
part P = box(40, 40, 20)
