// asmc check
ÿþ part P1 = box(1, 2, 3)
