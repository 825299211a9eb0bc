// asmc check
units mm deg
part P1 = bx(40, 40, 20)
