// asmc check
units mm deg
part P4 = cylinder(r: 15, h: 30, r: 10)
