// asmc check
units mm deg
part P4 = cylinder(r: 15, hieght: 30)
