// asmc check
units mm deg
/* a comment that never ends
part P1 = box(40, 40, 20)
