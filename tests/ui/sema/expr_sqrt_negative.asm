// asmc check
units mm deg
const depth = 10 mm
part P = box(sqrt(depth * depth - 200 mm * depth), 40, 20)
