// asmc check
units mm deg
part P1 = box(40, 40, 20.)
