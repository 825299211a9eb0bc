// asmc check
units mm deg
const pitch = 40 mm
part P = box(pitch + 30 deg, 40, 20)
