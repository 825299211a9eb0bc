// asmc check
units mm deg
part move = box(1, 2, 3)
