// asmc check
units mm
part P = box(NaN, 40, 20)
