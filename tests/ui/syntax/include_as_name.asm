// asmc check
// `include` is reserved like every other keyword, though `in` is a prefix of it.
units mm deg
const include = 5 mm
