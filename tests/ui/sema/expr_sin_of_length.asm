// asmc check
units mm deg
part P = box(40 * sin(30 mm), 40, 20)
