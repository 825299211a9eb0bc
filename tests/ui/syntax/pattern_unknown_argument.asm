// asmc check
units mm deg
solid Hole = cylinder(r: 4, h: 10)
part D = box(100, 100, 10) - linear(Hole, n: 3, stp: (20, 0, 0))
