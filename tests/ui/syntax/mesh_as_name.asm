// asmc check
// `mesh` is reserved since it reads a part from an STL file.
units mm deg
part mesh = box(10, 10, 10)
