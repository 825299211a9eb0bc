// asmc check
units mm deg
part P1 = box(40, 40, 20);
part P2 = box(40, 40, 20)
