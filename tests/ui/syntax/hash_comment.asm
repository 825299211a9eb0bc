// asmc check
units mm deg
# a comment in another language's style
part P1 = box(40, 40, 20)
