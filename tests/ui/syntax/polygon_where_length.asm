// asmc check
units mm deg
part P1 = box([(0, 0), (1, 0), (1, 1)], 40, 20)
