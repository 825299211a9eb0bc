// asmc check
units mm deg
const pitch = 40 mm
// A length times a length is an area: no size of a box.
part P = box(pitch * pitch, 40, 20)
