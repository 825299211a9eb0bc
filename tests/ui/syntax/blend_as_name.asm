// asmc check
// `blend` is reserved since it rounds via points.
units mm deg
part blend = box(10, 10, 10)
