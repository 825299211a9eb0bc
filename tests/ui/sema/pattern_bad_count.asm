// asmc check
units mm deg
solid Hole = cylinder(r: 4, h: 10)
const holes = 6
part A = box(100, 100, 10) - polar(Hole @ translate(50, 50, 0), n: holes / 4, r: 30)
part B = box(100, 100, 10) - linear(Hole, n: 0, step: (20, 0, 0))
part C = box(100, 100, 10) - linear(Hole, n: 3 mm, step: (20, 0, 0))
