// asmc check
units mm deg
part P1 = prism([(0, 0), (10, 0), (10)], h: 5)
