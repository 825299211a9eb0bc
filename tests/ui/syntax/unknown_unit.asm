// asmc check
part P1 = box(40 mm, 40 furlong, 20 mm)
