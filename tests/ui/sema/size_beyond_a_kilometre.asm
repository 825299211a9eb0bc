// asmc check
units mm
part P = box(1e308, 40, 20)
