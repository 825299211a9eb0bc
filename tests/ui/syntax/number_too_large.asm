// asmc check
units mm deg
part P1 = box(1e999, 40, 20)
