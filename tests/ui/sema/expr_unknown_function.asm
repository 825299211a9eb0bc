// asmc check
units mm deg
part P = box(40, 40 * sine(30 deg), 20)
