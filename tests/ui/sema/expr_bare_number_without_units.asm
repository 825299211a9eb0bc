// asmc check
const pitch = 40 mm
part P = box(pitch + 5, 40 mm, 20 mm)
