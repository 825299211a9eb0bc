// asmc check
units mm deg
part P = box(atan2(40 mm) * 1 mm, 40, 20)
